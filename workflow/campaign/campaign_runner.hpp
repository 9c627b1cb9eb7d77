#pragma once
// Runs a campaign's cases on this machine, N at a time, a case that starts from another's packing only
// once that one has finished; keeps campaign_manifest.json up to date and logs each case's end with its
// headline result. SIGINT/SIGTERM are forwarded to the running cases, which checkpoint and exit 130;
// nothing new starts, and the sweep returns 130 once they have all stopped.
#include "workflow/campaign/campaign_folder.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sfrdem::workflow::campaign {

struct RunnerSettings {
  std::string program;  // sfrdem
  int jobs = 1;
  int threads = 1;
  bool retry_failed = false;
};

// `statuses` are the case folders' states at the start; `manifest` the campaign manifest to keep
// updated. Returns 0 (all finished), 130 (interrupted) or 3 (a case failed, or could not run because
// the case making its packing failed).
int run_cases(const Campaign& campaign, const CampaignLayout& layout, const std::vector<CaseStatus>& statuses,
              nlohmann::json& manifest, const RunnerSettings& settings);

// The status line of a case before the sweep runs it ("finished", "failed: ...", "pending").
std::string initial_status(const CaseStatus& status, bool retry_failed);

std::string utc_now();

}  // namespace sfrdem::workflow::campaign
