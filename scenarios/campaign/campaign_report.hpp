#pragma once
// The campaign's human side: campaign.json (campaign_results.hpp) and report.md with the study's
// tables and figures. Couette: every case's half-width beside the SFR's; for a friction sweep the
// thesis's Table 6.1 (DEM b against mu_c beside the SFR b against phi for Ls = 3 d and 4 d) and the
// overlaid profiles, linear and semi-log; for a shear-rate sweep the collapse of the normalised
// profiles; for a radius sweep each cell against its SFR prediction. Silo: W^2(z) and the
// slope/intercept table. The figures come from plot_campaign.py (python3 + matplotlib); without them
// the tables are still written.
#include "scenarios/campaign/campaign_folder.hpp"

namespace sfrdem::scenarios::campaign {

// Writes campaign.json and report.md (and the figures) into the campaign folder; returns campaign.json.
nlohmann::json write_campaign_report(const Campaign& campaign, const CampaignLayout& layout);

}  // namespace sfrdem::scenarios::campaign
