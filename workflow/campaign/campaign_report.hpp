#pragma once
// The campaign's human side: campaign.json (campaign_results.hpp) and report.md with the study's
// tables and figures: the scene's table of cases, the replicas combined and the trend, then the
// scene's sections for what the campaign studies (SceneReporting in scenarios/scene_reporting.hpp;
// the Couette friction sweep gives the thesis's Table 6.1, for instance). The figures come from the
// scene's plot script (python3 + matplotlib); without them the tables are still written.
#include "workflow/campaign/campaign_folder.hpp"

namespace sfrdem::workflow::campaign {

// Writes campaign.json and report.md (and the figures) into the campaign folder; returns campaign.json.
nlohmann::json write_campaign_report(const Campaign& campaign, const CampaignLayout& layout);

}  // namespace sfrdem::workflow::campaign
