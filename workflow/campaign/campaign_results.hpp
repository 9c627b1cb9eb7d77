#pragma once
// The campaign's results gathered from its case folders: every case's parameters, status and headline
// metrics with their uncertainties (campaign.json), and the one-line headline logged when a case ends.
#include "workflow/campaign/campaign_folder.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace sfrdem::workflow::campaign {

// The scene's one-line headline of those metrics: "b = 2.31 +- 0.05 d (DEM, linear), SFR 2.40 d (H1)".
std::string headline(const scenarios::ScenarioType& type, const nlohmann::json& metrics);

// What the campaign studies, by its scene, from the keys it varies ("friction", "silo_width").
std::vector<std::string> studies(const Campaign& campaign);

// campaign.json: the campaign, and per case its id, parameters, status, folder, packing, metrics.
nlohmann::json collect_campaign_results(const Campaign& campaign, const CampaignLayout& layout);

}  // namespace sfrdem::workflow::campaign
