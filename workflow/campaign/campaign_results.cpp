#include "workflow/campaign/campaign_results.hpp"

#include "io/json_path.hpp"
#include "io/results_folder.hpp"
#include "workflow/campaign/replica_groups.hpp"
#include "scenarios/scene_reporting.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace sfrdem::workflow::campaign {

namespace fs = std::filesystem;
using nlohmann::json;

std::string headline(const scenarios::ScenarioType& type, const json& m) {
  if (type.reporting.headline) return type.reporting.headline(m);
  return fmt::format("{:.3g} particle-steps in {}", io::number_at(m, "/cost/particle_steps"),
                     scenarios::value_with_error(io::number_at(m, "/cost/wall_seconds"), NAN, " s"));
}

std::vector<std::string> studies(const Campaign& campaign) {
  return campaign.type->reporting.studies ? campaign.type->reporting.studies(campaign.varied_keys)
                                          : std::vector<std::string>{};
}

json collect_campaign_results(const Campaign& campaign, const CampaignLayout& layout) {
  json out;
  out["campaign"] = campaign.spec.name;
  out["description"] = campaign.spec.description;
  out["scenario"] = campaign.type->name;
  out["varied"] = campaign.varied_keys;
  out["studies"] = studies(campaign);
  out["cases"] = json::array();
  for (const auto& c : campaign.cases) {
    json entry;
    entry["id"] = c.id;
    json parameters = json::object();
    for (const auto& s : c.settings) parameters[s.key] = s.value;
    entry["parameters"] = parameters;
    entry["folder"] = CampaignLayout::case_name(c.id);
    entry["packing_from"] = c.packing_from.empty() ? json() : json(c.packing_from);
    const fs::path manifest = fs::path(layout.case_dir(c.id)) / "manifest.json";
    json m;
    if (fs::exists(manifest)) m = io::Manifest::read(layout.case_dir(c.id));
    entry["status"] = m.is_object() ? m.value("status", "unknown") : "not started";
    entry["metrics"] = entry["status"] == "finished" ? scenarios::run_metrics(campaign.type->reporting, m) : json();
    out["cases"].push_back(entry);
  }
  const scenarios::SceneReporting& reporting = campaign.type->reporting;
  if (reporting.campaign_results) {
    std::vector<scenarios::ReportedCase> cases;
    for (const auto& c : campaign.cases) cases.push_back({c.id, c.scene});
    reporting.campaign_results(cases, campaign.spec.file, out);
  }
  out["replica_groups"] = replica_groups(reporting.observables, out);
  const auto s = studies(campaign);
  for (const auto& t : reporting.trends)
    if (std::find(s.begin(), s.end(), t.study) != s.end()) out["trend"] = trend(out["replica_groups"], t.parameter, t.observable);
  return out;
}

}  // namespace sfrdem::workflow::campaign
