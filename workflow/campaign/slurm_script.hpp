#pragma once
// A campaign as a Slurm job array: the case lists (cases.txt: the cases that make their own packing;
// cases-shared-packing.txt: those that start from another's, run as a second array that waits for
// the first with --dependency=afterok), sweep.slurm (one case per array task: `sfrdem run` on its
// scene, resuming from a checkpoint when there is one, skipping a finished case) and submit.sh, which
// submits both arrays and a last job that gathers the campaign report.
#include "workflow/campaign/campaign_folder.hpp"

#include <string>

namespace sfrdem::workflow::campaign {

struct SlurmSettings {
  std::string program;        // absolute path of sfrdem
  std::string campaign_file;  // absolute path of the campaign file (for the report job)
  int threads = 1;            // --cpus-per-task
  double case_seconds = 0.0;  // the longest case's estimate (0: unknown), for --time
};

// Writes cases.txt, cases-shared-packing.txt (when some case reuses a packing), sweep.slurm and
// submit.sh into the campaign folder.
void write_slurm_files(const Campaign& campaign, const CampaignLayout& layout, const SlurmSettings& settings);

}  // namespace sfrdem::workflow::campaign
