#include "workflow/campaign/packing_sharing.hpp"

#include "scenarios/scenario.hpp"

#include <map>

namespace sfrdem::workflow::campaign {

using nlohmann::json;

std::vector<std::string> post_packing_prefixes(const std::string& scenario) {
  const scenarios::ScenarioType* type = scenarios::ScenarioRegistry::find(scenario);
  return type ? type->post_packing_keys : std::vector<std::string>{};
}


std::string shared_packing_file(const std::string& producer_id) { return "../cases/" + producer_id + "/packing.dump"; }

namespace {

void flatten(const json& node, const std::string& path, std::map<std::string, json>& out) {
  if (node.is_object()) {
    for (const auto& [name, value] : node.items()) flatten(value, path.empty() ? name : path + "." + name, out);
    return;
  }
  out[path] = node;
}

// Everything that shapes the packing. packing.save only decides whether it is written; a derived seed
// is left out because a group's seed comes from the case that makes its packing.
std::string packing_signature(const json& scene, const std::vector<std::string>& post_packing, bool seed_derived) {
  std::map<std::string, json> keys;
  flatten(scene, "", keys);
  json signature = json::object();
  for (const auto& [key, value] : keys) {
    bool later = key == "packing.save" || (seed_derived && key == "seed");
    for (const auto& prefix : post_packing) later = later || key.rfind(prefix, 0) == 0;
    if (!later) signature[key] = value;
  }
  return signature.dump();
}

}  // namespace

void share_packings(Campaign& campaign) {
  const auto post_packing = post_packing_prefixes(campaign.type->name);
  if (post_packing.empty()) return;
  std::map<std::string, std::size_t> producer_of;  // signature -> index of the case that makes it
  for (std::size_t k = 0; k < campaign.cases.size(); ++k) {
    CampaignCase& c = campaign.cases[k];
    const json method_value = scene_value(c.scene, "packing.method");
    const std::string method = method_value.is_string() ? method_value.get<std::string>() : "";
    // A case that already starts from a file has nothing to share.
    if (method != "pour" && method != "generate") continue;
    const auto [it, first] = producer_of.emplace(packing_signature(c.scene, post_packing, campaign.seed_derived), k);
    if (first) continue;
    CampaignCase& producer = campaign.cases[it->second];
    producer.packing_users.push_back(c.id);
    set_scene_value(producer.scene, "packing.save", true);
    c.packing_from = producer.id;
    if (campaign.seed_derived) c.scene["seed"] = producer.scene["seed"];
    set_scene_value(c.scene, "packing.method", "file");
    set_scene_value(c.scene, "packing.file", shared_packing_file(producer.id));
    for (const std::string& key : campaign.type->pour_only_keys)
      if (!scene_value(c.scene, key).is_null()) set_scene_value(c.scene, key, nullptr);
  }
}

}  // namespace sfrdem::workflow::campaign
