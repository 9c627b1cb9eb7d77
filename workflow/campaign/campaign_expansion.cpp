#include "workflow/campaign/campaign_expansion.hpp"

#include "io/config_error.hpp"
#include "io/json_path.hpp"
#include "workflow/campaign/case_naming.hpp"
#include "workflow/campaign/packing_sharing.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

namespace sfrdem::workflow::campaign {

namespace fs = std::filesystem;
using nlohmann::json;

const CampaignCase* Campaign::find(const std::string& id) const {
  for (const auto& c : cases)
    if (c.id == id) return &c;
  return nullptr;
}

long long seed_from_id(const std::string& id) {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char ch : id) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  return static_cast<long long>(h % 2147483647ull);
}

json scene_value(const json& scene, const std::string& key) {
  const json* value = io::find_path(scene, key);
  return value ? *value : json();
}

void set_scene_value(json& scene, const std::string& key, const json& value) { io::set_path(scene, key, value); }

namespace {

struct Context {
  const CampaignSpec& spec;
  const scenarios::ScenarioType& type;
  io::Schema schema;
};

bool is_section(const io::Schema& schema, const std::string& key) {
  for (const auto& k : schema.keys())
    if (k.path.rfind(key + ".", 0) == 0) return true;
  return false;
}

std::string keys_under(const io::Schema& schema, const std::string& section) {
  std::string list;
  for (const auto& k : schema.keys())
    if (section.empty() || k.path.rfind(section + ".", 0) == 0) scenarios::append_item(list, k.path);
  return list;
}

// A setting must name a key of the scene. An object given for a section ("geometry": {...}) stands for
// the keys inside it.
void check_setting(const Context& c, const Setting& s, std::vector<Setting>& out) {
  if (s.key == "scenario")
    throw io::ConfigError(c.spec.file, s.where, "a campaign varies one scene: the scenario cannot change per case");
  if (c.schema.find(s.key)) {
    out.push_back(s);
    return;
  }
  if (is_section(c.schema, s.key)) {
    if (!s.value.is_object())
      throw io::ConfigError(c.spec.file, s.where,
                            "'" + s.key + "' is a section of scene '" + c.type.name +
                                "', not a key: name one of its keys (" + keys_under(c.schema, s.key) + ")");
    for (const auto& [name, value] : s.value.items())
      check_setting(c, {s.key + "." + name, value, s.where + "." + name}, out);
    return;
  }
  const std::string section = s.key.substr(0, s.key.find('.'));
  const std::string near = is_section(c.schema, section) ? keys_under(c.schema, section) : keys_under(c.schema, "");
  throw io::ConfigError(c.spec.file, s.where,
                        "scene '" + c.type.name + "' has no key '" + s.key + "' (its keys: " + near + ")");
}

std::vector<Setting> checked(const Context& c, const std::vector<Setting>& settings) {
  std::vector<Setting> out;
  for (const auto& s : settings) check_setting(c, s, out);
  return out;
}

// Relative file names in a scene are relative to the file that holds it; a case's scene lives
// elsewhere, so they become absolute. (Only keys named "file" hold paths.)
json absolute_path(const io::Schema& schema, const std::string& key, const json& value, const std::string& anchor) {
  const io::KeySpec* spec = schema.find(key);
  const bool is_path = spec && spec->type == io::KeyType::text && (key == "file" || key.ends_with(".file"));
  if (!is_path || !value.is_string() || value.get<std::string>().empty()) return value;
  const fs::path p(value.get<std::string>());
  if (p.is_absolute()) return value;
  return fs::absolute(fs::path(anchor).parent_path() / p).lexically_normal().string();
}

json absolute_paths(const io::Schema& schema, json scene, const std::string& anchor) {
  for (const auto& k : schema.keys()) {
    const json v = scene_value(scene, k.path);
    if (!v.is_null()) {
      const json a = absolute_path(schema, k.path, v, anchor);
      if (a != v) set_scene_value(scene, k.path, a);
    }
  }
  return scene;
}

[[noreturn]] void refuse_case(const Context& c, const CampaignCase& kase, const io::ConfigError& e) {
  std::string where = c.spec.base_where.empty() ? "base (" + c.spec.base_file + ")" : c.spec.base_where;
  for (const auto& s : kase.settings)
    if (e.path() == s.key || e.path().rfind(s.key + ".", 0) == 0 || e.path().rfind(s.key + "[", 0) == 0) where = s.where;
  const std::string settings = describe_settings(kase.settings);
  throw io::ConfigError(c.spec.file, where,
                        "case '" + kase.id + "'" + (settings.empty() ? "" : " (" + settings + ")") + ": " +
                            (e.path().empty() ? "" : e.path() + ": ") + e.reason());
}

// The cases before their scenes: every entry of "cases" (or the base alone) with every point of the
// "vary" product, the first vary key varying slowest.
std::vector<CampaignCase> combine(const Context& c) {
  std::vector<CaseSpec> entries = c.spec.cases;
  if (entries.empty()) entries.push_back({});
  std::vector<std::vector<Setting>> points{{}};
  for (const auto& axis : c.spec.vary) {
    std::vector<std::vector<Setting>> next;
    for (const auto& point : points)
      for (const auto& value : axis.values) {
        auto p = point;
        p.push_back(value);
        next.push_back(std::move(p));
      }
    points = std::move(next);
  }
  // A key the scene lacks is reported at the key, before its values.
  for (const auto& axis : c.spec.vary) checked(c, {{axis.key, axis.values.front().value, quoted_key("vary", axis.key)}});
  for (auto& point : points) point = checked(c, point);
  for (auto& entry : entries) {
    entry.settings = checked(c, entry.settings);
    if (!entry.name.empty()) check_case_name(c.spec.file, entry.where + ".name", entry.name);
  }
  std::vector<std::string> keys;
  for (const auto& entry : entries)
    for (const auto& s : entry.settings) keys.push_back(s.key);
  for (const auto& point : points)
    for (const auto& s : point) keys.push_back(s.key);
  const CaseNamer namer(keys);

  std::vector<CampaignCase> out;
  for (const auto& entry : entries) {
    std::set<std::string> set_here;
    for (const auto& s : entry.settings)
      if (!set_here.insert(s.key).second) throw io::ConfigError(c.spec.file, s.where, "sets " + s.key + " twice");
    for (const auto& point : points) {
      CampaignCase k;
      k.settings = entry.settings;
      for (const auto& s : point) {
        if (set_here.count(s.key))
          throw io::ConfigError(c.spec.file, s.where, "varies " + s.key + ", which " + entry.where + " already sets");
        k.settings.push_back(s);
      }
      k.where = !entry.where.empty() ? entry.where : (point.empty() ? std::string("base") : point.front().where);
      k.id = namer.id(entry.name, entry.settings, point);
      out.push_back(std::move(k));
    }
  }
  return out;
}

void check_unique_ids(const CampaignSpec& spec, const std::vector<CampaignCase>& cases) {
  std::map<std::string, std::string> seen;
  for (const auto& k : cases) {
    const auto [it, fresh] = seen.emplace(k.id, k.where);
    if (!fresh)
      throw io::ConfigError(spec.file, k.where,
                            "case id '" + k.id + "' is used twice (also by " + it->second +
                                "): give the cases distinct names or values");
  }
}

void check_distinct_scenes(const Campaign& campaign) {
  std::map<std::string, std::string> seen;
  for (const auto& k : campaign.cases) {
    json scene = k.scene;
    if (campaign.seed_derived) scene.erase("seed");
    const auto [it, fresh] = seen.emplace(scene.dump(), k.id);
    if (!fresh)
      throw io::ConfigError(campaign.spec.file, k.where,
                            "case '" + k.id + "' is the same scene as case '" + it->second + "'");
  }
}

}  // namespace

Campaign expand_campaign(const CampaignSpec& spec) {
  const std::string base_path = spec.base_where.empty() ? "scenario" : "base.scenario";
  if (!spec.base.is_object()) throw io::ConfigError(spec.base_file, spec.base_where, "the base scene must be a JSON object");
  if (!spec.base.contains("scenario") || !spec.base["scenario"].is_string())
    throw io::ConfigError(spec.base_file, base_path, "missing: the base scene must name its scenario");
  const std::string name = spec.base["scenario"].get<std::string>();
  const scenarios::ScenarioType* type = scenarios::ScenarioRegistry::find(name);
  if (!type) {
    std::string known;
    for (const auto* t : scenarios::ScenarioRegistry::all()) scenarios::append_item(known, t->name);
    throw io::ConfigError(spec.base_file, base_path, "unknown scenario '" + name + "' (known: " + known + ")");
  }
  const Context c{spec, *type, type->schema()};

  Campaign campaign;
  campaign.spec = spec;
  campaign.type = type;
  campaign.cases = combine(c);
  check_unique_ids(spec, campaign.cases);

  bool seed_set = spec.base.contains("seed");
  for (const auto& k : campaign.cases)
    for (const auto& s : k.settings) {
      seed_set = seed_set || s.key == "seed";
      if (std::find(campaign.varied_keys.begin(), campaign.varied_keys.end(), s.key) == campaign.varied_keys.end())
        campaign.varied_keys.push_back(s.key);
    }
  campaign.seed_derived = c.schema.find("seed") != nullptr && !seed_set;

  const json base = absolute_paths(c.schema, spec.base, spec.base_file);
  for (auto& k : campaign.cases) {
    json raw = base;
    for (const auto& s : k.settings) set_scene_value(raw, s.key, absolute_path(c.schema, s.key, s.value, spec.file));
    if (campaign.seed_derived) raw["seed"] = seed_from_id(k.id);
    try {
      k.scene = scenarios::load_scene(raw, spec.file).config.json();
    } catch (const io::ConfigError& e) {
      refuse_case(c, k, e);
    }
  }
  check_distinct_scenes(campaign);

  if (spec.share_packings) share_packings(campaign);
  // The scenes as they will run (a case that starts from another's packing reads a file) pass the
  // scene's checks once more, and give the cost estimates.
  for (auto& k : campaign.cases) {
    try {
      const scenarios::LoadedScene scene = scenarios::load_scene(k.scene, spec.file);
      k.particle_steps = type->estimate_particle_steps ? type->estimate_particle_steps(scene.config) : NAN;
      if (const auto planned = scene.scenario->planned_particles(); planned.count > 0) k.particles = planned.count;
    } catch (const io::ConfigError& e) {
      refuse_case(c, k, e);
    }
  }
  return campaign;
}

}  // namespace sfrdem::workflow::campaign
