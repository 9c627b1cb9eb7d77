#pragma once
// `sfrdem sweep`: expand a campaign, print its plan and estimated cost, then run its cases N at a
// time as `sfrdem run` subprocesses (or write a Slurm job array instead), resuming whatever an earlier
// sweep left unfinished, and gather the campaign report when every case has ended.
#include "workflow/campaign/campaign_spec.hpp"

#include <string>

namespace sfrdem::workflow::campaign {

struct SweepOptions {
  std::string campaign_file;
  std::string out;         // the campaign folder; default results/<campaign file stem>
  std::string slurm_dir;   // --emit-slurm: expand into this folder and write the Slurm files; run nothing
  int jobs = 0;            // cases at once; 0: one per core (on one thread each), at most the cases to run
  int threads = 0;         // per case; 0: max(1, cores / jobs)
  double throughput = 0;   // particle-steps/s per case for the estimate; 0: measure it
  bool dry_run = false;    // validate and print the plan and cost; write nothing
  bool report_only = false;
  bool retry_failed = false;
  std::string program;     // the sfrdem binary the cases run with
};

// Returns the exit status: 0 every case finished, 130 interrupted (cases checkpointed; run the same
// command again to continue), 3 a case failed. Bad input throws io::ConfigError before anything is
// written.
int run_sweep(const SweepOptions& options);
// The same for a campaign already read (a speed-accuracy study builds its own); options.campaign_file
// still names the file that the Slurm script's report command and the default folder refer to.
int run_campaign(const CampaignSpec& spec, const SweepOptions& options);

}  // namespace sfrdem::workflow::campaign
