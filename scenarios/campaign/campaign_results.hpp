#pragma once
// The campaign's results gathered from its case folders: every case's parameters, status and headline
// metrics with their uncertainties (campaign.json), and the one-line headline logged when a case ends.
#include "scenarios/campaign/campaign_folder.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace sfrdem::scenarios::campaign {

// The headline metrics of a finished case, read from its manifest (results.comparison, results.couette
// or results.silo, packing and cost). Couette: the half-widths (DEM with block errors, SFR H1/H2/raw,
// both fitted quantities); silo: the W^2(z) slope and intercept (DEM with errors, SFR, theory), the
// widths per height and the flow rate. Other scenes: their results as they are.
nlohmann::json case_metrics(const std::string& scenario, const nlohmann::json& case_manifest);

// "b = 2.31 +- 0.05 d (DEM, linear), SFR 2.40 d (H1)" or "W^2 slope 3.8 +- 0.2 d (SFR 4.0 d)".
std::string headline(const std::string& scenario, const nlohmann::json& metrics);

// What the campaign studies, from the keys it varies: "friction", "shear_rate", "radius" (Couette),
// "silo_width" (every silo campaign).
std::vector<std::string> studies(const Campaign& campaign);

// campaign.json: the campaign, and per case its id, parameters, status, folder, packing, metrics.
nlohmann::json collect_campaign_results(const Campaign& campaign, const CampaignLayout& layout);

}  // namespace sfrdem::scenarios::campaign
