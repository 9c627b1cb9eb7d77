#pragma once
// A campaign file as written: a name, a base scene and the parameter values of a study (a friction,
// radius or shear-rate sweep of docs/physics/dem.md §5.3). This checks the file's own structure; whether the
// values suit the scene is checked by the expansion (campaign_expansion.hpp), before anything runs.
//
//   {"campaign": "friction-sweep", "description": "...",
//    "base": {scene object} or "path/to/scene.json" (relative to the campaign file),
//    "vary": {"contact.mu": [0.1, 0.3, 0.5]},                      Cartesian product of the lists
//    "cases": [{"name": "narrow", "geometry.inner_radius": 30, "geometry.outer_radius": 50}, ...]}
//
// Keys that change together (r_in with r_out, omega with its windows) go in one entry of "cases";
// with both blocks every case is combined with every point of the "vary" product.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sfrdem::workflow::campaign {

// One scene key set to one value, and where the campaign file says so (errors point there).
struct Setting {
  std::string key;  // a dotted scene key, e.g. "contact.mu"
  nlohmann::json value;
  std::string where;  // its JSON path in the campaign file, e.g. vary["contact.mu"][2]
};

struct VaryAxis {
  std::string key;
  std::vector<Setting> values;
};

struct CaseSpec {
  std::string name;   // empty: the case is named after its settings
  std::string where;  // cases[k]
  std::vector<Setting> settings;
};

struct CampaignSpec {
  std::string file;  // the campaign file
  std::string name;
  std::string description;
  nlohmann::json base;      // the base scene as written
  std::string base_file;    // the file holding it (the campaign file when it is inline)
  std::string base_where;   // "base" when inline, "" when the base has its own file
  std::vector<VaryAxis> vary;   // in the order written
  std::vector<CaseSpec> cases;  // empty: one case per point of the vary product
  nlohmann::json input;         // the campaign file's content (recorded in the manifest)
  // Cases that agree on every packing key start from one saved packing (packing_sharing.hpp). A
  // speed-accuracy study turns this off: a packing read back from its dump is not the packing in
  // memory (histories restart, positions are rounded), and each variant's cost includes its packing.
  bool share_packings = true;
};

// Reads and checks a campaign file. Throws io::ConfigError naming the file, the JSON path and the reason.
CampaignSpec read_campaign_file(const std::string& file);
// The same for a campaign held in memory; `file` names it in errors and anchors relative paths.
CampaignSpec parse_campaign(const nlohmann::ordered_json& input, const std::string& file);

// JSON path of a dotted key inside a block: vary["contact.mu"].
std::string quoted_key(const std::string& block, const std::string& key);

}  // namespace sfrdem::workflow::campaign
