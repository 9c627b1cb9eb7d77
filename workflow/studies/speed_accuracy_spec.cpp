#include "workflow/studies/speed_accuracy_spec.hpp"

#include "io/config_error.hpp"
#include "workflow/campaign/campaign_expansion.hpp"
#include "workflow/campaign/case_naming.hpp"
#include "scenarios/scenario.hpp"
#include "scenarios/scene_builder.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

namespace sfrdem::workflow {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

json plain(const ordered_json& j) { return json::parse(j.dump()); }

// A knob's value: a positive number, or NaN when the entry does not use it.
double positive_knob(const ordered_json& entry, const char* key, const std::string& file, const std::string& where) {
  if (!entry.contains(key)) return NAN;
  const ordered_json& v = entry[key];
  if (!v.is_number() || !(v.get<double>() > 0.0) || !std::isfinite(v.get<double>()))
    throw io::ConfigError(file, where + "." + key, "must be a positive number, got " + v.dump());
  return v.get<double>();
}

// Scene settings as written, a section object ("geometry": {...}) standing for the keys in it.
void flatten(const std::string& key, const json& value, const std::string& where, std::vector<campaign::Setting>& out) {
  if (value.is_object()) {
    for (const auto& [name, inner] : value.items()) flatten(key + "." + name, inner, where + "." + name, out);
    return;
  }
  out.push_back({key, value, where});
}

StudyVariant read_variant(const ordered_json& entry, const std::string& where, const SpeedAccuracySpec& spec) {
  const std::string& file = spec.file;
  if (!entry.is_object()) throw io::ConfigError(file, where, "must be an object: a name, a knob and its settings");
  StudyVariant v;
  v.where = where;
  for (const char* key : {"name", "knob"}) {
    if (!entry.contains(key) || !entry[key].is_string() || entry[key].get<std::string>().empty())
      throw io::ConfigError(file, where + "." + key, "missing: every variant needs a non-empty string here");
  }
  v.name = entry["name"].get<std::string>();
  v.knob = entry["knob"].get<std::string>();
  campaign::check_case_name(file, where + ".name", v.name);
  if (v.name == kReferenceVariant)
    throw io::ConfigError(file, where + ".name", "'reference' names the base scene itself: choose another name");
  const double scale = positive_knob(entry, "stiffness_scale", file, where);
  const double dt_over_tc = positive_knob(entry, "dt_over_tc", file, where);

  json scene = spec.campaign.base;
  for (const auto& [key, value] : entry.items()) {
    if (key == "name" || key == "knob" || key == "stiffness_scale" || key == "dt_over_tc") continue;
    flatten(key, plain(value), campaign::quoted_key(where, key), v.settings);
  }
  if (v.settings.empty() && std::isnan(scale) && std::isnan(dt_over_tc))
    throw io::ConfigError(file, where, "changes nothing: give scene keys, stiffness_scale or dt_over_tc");
  for (const auto& s : v.settings) campaign::set_scene_value(scene, s.key, s.value);
  v.as_written = plain(entry);
  v.as_written.erase("name");
  v.as_written.erase("knob");

  io::Config config{json::object(), file};
  try {
    config = scenarios::load_scene(scene, file).config;
  } catch (const io::ConfigError& e) {
    std::string at = where;  // the variant's own setting that the scene refused, if it is one
    for (const auto& s : v.settings)
      if (e.path() == s.key) at = s.where;
    throw io::ConfigError(file, at, "variant '" + v.name + "': " + (e.path().empty() ? "" : e.path() + ": ") + e.reason());
  }
  std::vector<campaign::Setting> knobs;
  try {
    knobs = knob_settings(config, scale, dt_over_tc, where);
  } catch (const std::invalid_argument& e) {
    throw io::ConfigError(file, where, e.what());
  }
  for (const auto& k : knobs) {
    for (const auto& s : v.settings)
      if (s.key == k.key)
        throw io::ConfigError(file, s.where, "sets " + s.key + ", which the variant's " + k.where.substr(where.size() + 1) +
                                                 " sets too: give one or the other");
    v.settings.push_back(k);
  }
  return v;
}

}  // namespace

std::vector<campaign::Setting> knob_settings(const io::Config& scene, double scale, double dt_over_tc,
                                             const std::string& where) {
  std::vector<campaign::Setting> out;
  const bool hooke = scene.text("contact.law") == "hooke";
  double dt = scene.number("time.dt");
  json adjusted = scene.json();
  if (!std::isnan(scale)) {
    // e_n is kept when t_c scales as the damping time: for Hooke t_c ~ kn^(-1/2); for Hertz the
    // collision at a given impact speed lasts ~ kn^(-2/5) and its damping term scales as gamma t_c^(3/2).
    const double damping = std::pow(scale, hooke ? -0.5 : -0.6);
    const double step = std::pow(scale, hooke ? 0.5 : 0.4);
    const std::string w = where + ".stiffness_scale";
    out.push_back({"contact.kn", scene.number("contact.kn") / scale, w});
    if (!scene.is_null("contact.kt")) out.push_back({"contact.kt", scene.number("contact.kt") / scale, w});
    out.push_back({"contact.gamma_n", scene.number("contact.gamma_n") * damping, w});
    if (scene.number("contact.gamma_t") != 0.0) out.push_back({"contact.gamma_t", scene.number("contact.gamma_t") * damping, w});
    dt *= step;
    out.push_back({"time.dt", dt, w});
  }
  if (!std::isnan(dt_over_tc)) {
    for (const auto& s : out) campaign::set_scene_value(adjusted, s.key, s.value);
    const double tc = scenarios::pair_collision_scales(io::Config(adjusted, scene.file())).collision_time;
    if (!(tc > 0.0) || !std::isfinite(tc)) throw std::invalid_argument("the collision time of this law is not defined");
    std::erase_if(out, [](const campaign::Setting& s) { return s.key == "time.dt"; });
    out.push_back({"time.dt", dt_over_tc * tc, where + ".dt_over_tc"});
  }
  return out;
}

SpeedAccuracySpec read_speed_accuracy_file(const std::string& file, bool full) {
  const ordered_json input = io::read_ordered_json_file(file);
  SpeedAccuracySpec spec;
  spec.file = file;
  if (!input.is_object()) throw io::ConfigError(file, "", "a speed-accuracy study must be a JSON object");
  static const std::set<std::string> known = {"study", "description", "base", "significance", "variants", "full_variants"};
  for (const auto& [key, value] : input.items())
    if (!known.count(key))
      throw io::ConfigError(file, key,
                            "unknown key (known keys here: study, description, base, significance, variants, full_variants)");
  if (!input.contains("study") || !input["study"].is_string() || input["study"].get<std::string>().empty())
    throw io::ConfigError(file, "study", "missing: give the study a name (a string)");
  spec.name = input["study"].get<std::string>();
  if (input.contains("significance")) {
    const auto& k = input["significance"];
    if (!k.is_number() || !(k.get<double>() > 0.0))
      throw io::ConfigError(file, "significance", "must be a positive number of combined standard errors");
    spec.significance = k.get<double>();
  }
  // The base is read as a campaign's base would be (an object, or a file relative to this one).
  ordered_json as_campaign = {{"campaign", spec.name}};
  if (input.contains("description")) as_campaign["description"] = input["description"];
  if (input.contains("base")) as_campaign["base"] = input["base"];
  spec.campaign = campaign::parse_campaign(as_campaign, file);
  spec.description = spec.campaign.description;
  spec.campaign.share_packings = false;  // every variant builds its own packing, from the same seed
  const std::string scenario_key = spec.campaign.base_where.empty() ? "scenario" : "base.scenario";
  const auto named = spec.campaign.base.find("scenario");
  if (named == spec.campaign.base.end() || !named->is_string())
    throw io::ConfigError(spec.campaign.base_file, scenario_key, "the base scene must name its scenario (a string)");
  const std::string scenario = named->get<std::string>();
  const scenarios::ScenarioType* type = scenarios::ScenarioRegistry::find(scenario);
  if (!type || type->reporting.observables.empty()) {
    std::string judged;
    for (const scenarios::ScenarioType* t : scenarios::ScenarioRegistry::all())
      if (!t->reporting.observables.empty()) judged += (judged.empty() ? "" : ", ") + t->name;
    throw io::ConfigError(spec.campaign.base_file, scenario_key,
                          "the study judges the observables a scene reports, and scenario '" + scenario +
                              "' reports none (use one of: " + judged + ")");
  }
  // Every variant starts from the same seed, so that they differ by their knob and not by their packing.
  if (!spec.campaign.base.contains("seed")) spec.campaign.base["seed"] = 1;

  spec.variants.push_back({kReferenceVariant, "reference", "base", json::object(), {}});
  for (const char* block : {"variants", "full_variants"}) {
    if (!input.contains(block)) continue;
    const ordered_json& list = input[block];
    if (!list.is_array() || list.empty())
      throw io::ConfigError(file, block, "must be a non-empty list of variants");
    if (std::string(block) == "full_variants" && !full) continue;
    for (std::size_t k = 0; k < list.size(); ++k)
      spec.variants.push_back(read_variant(list[k], std::string(block) + "[" + std::to_string(k) + "]", spec));
  }
  if (spec.variants.size() < 2) throw io::ConfigError(file, "variants", "missing: give at least one variant of the base");
  for (const auto& v : spec.variants) spec.campaign.cases.push_back({v.name, v.where, v.settings});
  return spec;
}

}  // namespace sfrdem::workflow
