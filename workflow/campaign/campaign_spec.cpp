#include "workflow/campaign/campaign_spec.hpp"

#include "io/config.hpp"
#include "io/config_error.hpp"

#include <filesystem>
#include <set>

namespace sfrdem::workflow::campaign {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

// The campaign keeps the order of its blocks as written (the first "vary" key varies slowest), so it
// is read as an ordered_json; scenes are plain json, as the registry takes them.
nlohmann::json plain(const ordered_json& j) { return nlohmann::json::parse(j.dump()); }

std::string case_where(std::size_t k) { return "cases[" + std::to_string(k) + "]"; }

void parse_vary(const ordered_json& vary, CampaignSpec& spec) {
  if (!vary.is_object()) throw io::ConfigError(spec.file, "vary", "must be an object of dotted scene keys and lists of values");
  if (vary.empty()) throw io::ConfigError(spec.file, "vary", "is empty: name at least one key and its values");
  for (const auto& [key, values] : vary.items()) {
    const std::string where = quoted_key("vary", key);
    if (!values.is_array())
      throw io::ConfigError(spec.file, where, "must be a list of values (one case per value), got " + values.dump());
    if (values.empty()) throw io::ConfigError(spec.file, where, "is an empty list: give at least one value");
    VaryAxis axis{key, {}};
    for (std::size_t n = 0; n < values.size(); ++n)
      axis.values.push_back({key, plain(values[n]), where + "[" + std::to_string(n) + "]"});
    spec.vary.push_back(std::move(axis));
  }
}

void parse_cases(const ordered_json& cases, CampaignSpec& spec) {
  if (!cases.is_array()) throw io::ConfigError(spec.file, "cases", "must be a list of objects of scene settings");
  if (cases.empty()) throw io::ConfigError(spec.file, "cases", "is an empty list: give at least one case");
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const ordered_json& item = cases[k];
    CaseSpec c;
    c.where = case_where(k);
    if (!item.is_object()) throw io::ConfigError(spec.file, c.where, "must be an object of scene settings");
    for (const auto& [key, value] : item.items()) {
      if (key == "name") {
        if (!value.is_string() || value.get<std::string>().empty())
          throw io::ConfigError(spec.file, c.where + ".name", "must be a non-empty string");
        c.name = value.get<std::string>();
        continue;
      }
      c.settings.push_back({key, plain(value), quoted_key(c.where, key)});
    }
    spec.cases.push_back(std::move(c));
  }
}

}  // namespace

std::string quoted_key(const std::string& block, const std::string& key) { return block + "[\"" + key + "\"]"; }

CampaignSpec parse_campaign(const ordered_json& input, const std::string& file) {
  CampaignSpec spec;
  spec.file = file;
  spec.input = plain(input);
  if (!input.is_object()) throw io::ConfigError(file, "", "a campaign must be a JSON object");
  static const std::set<std::string> known = {"campaign", "description", "base", "vary", "cases"};
  for (const auto& [key, value] : input.items())
    if (!known.count(key))
      throw io::ConfigError(file, key, "unknown key (known keys here: campaign, description, base, vary, cases)");
  if (!input.contains("campaign") || !input["campaign"].is_string() || input["campaign"].get<std::string>().empty())
    throw io::ConfigError(file, "campaign", "missing: give the campaign a name (a string)");
  spec.name = input["campaign"].get<std::string>();
  if (input.contains("description")) {
    if (!input["description"].is_string()) throw io::ConfigError(file, "description", "must be a string");
    spec.description = input["description"].get<std::string>();
  }
  if (!input.contains("base")) throw io::ConfigError(file, "base", "missing: give the base scene (an object or a file)");
  const ordered_json& base = input["base"];
  if (base.is_string()) {
    const fs::path path = fs::path(file).parent_path() / base.get<std::string>();
    if (!fs::exists(path)) throw io::ConfigError(file, "base", "the base scene file " + path.string() + " does not exist");
    if (fs::is_directory(path)) throw io::ConfigError(file, "base", path.string() + " is a folder, not a scene file");
    spec.base_file = path.lexically_normal().string();
    spec.base = io::read_json_file(spec.base_file);
  } else if (base.is_object()) {
    spec.base_file = file;
    spec.base_where = "base";
    spec.base = plain(base);
  } else {
    throw io::ConfigError(file, "base", "must be a scene object or the path of a scene JSON file");
  }
  if (input.contains("vary")) parse_vary(input["vary"], spec);
  if (input.contains("cases")) parse_cases(input["cases"], spec);
  return spec;
}

CampaignSpec read_campaign_file(const std::string& file) { return parse_campaign(io::read_ordered_json_file(file), file); }

}  // namespace sfrdem::workflow::campaign
