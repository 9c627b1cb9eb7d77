// sfrdem sweep FILE.json [--jobs N] [--threads T] [--out DIR] [--emit-slurm DIR] [--dry-run]
//                        [--report-only] [--retry-failed] [--throughput X]
#include "app/command.hpp"
#include "workflow/campaign/sweep.hpp"

#include <cstdlib>
#include <memory>

namespace sfrdem::app {
namespace {

const CommandRegistration registration{"sweep", [](CLI::App& program) {
  auto o = std::make_shared<workflow::campaign::SweepOptions>();
  auto* sweep = program.add_subcommand(
      "sweep", "run a campaign: one case per parameter value, N at a time, resumable, then one report for the study");
  sweep->add_option("file", o->campaign_file, "campaign JSON file")->required()->check(CLI::ExistingFile);
  sweep->add_option("--out", o->out, "campaign folder (default results/<file stem>)");
  sweep->add_option("--jobs", o->jobs,
                    "cases run at once (default: one per core this process may use, on one thread each, at most the "
                    "cases to run)")
      ->check(CLI::Range(1, 1024));
  sweep->add_option("--threads", o->threads, "threads per case (default: the cores this process may use / jobs, at least 1)")
      ->check(CLI::Range(1, 1024));
  sweep->add_option("--emit-slurm", o->slurm_dir,
                    "write the case files and a Slurm job array (sweep.slurm, submit.sh) into this folder; run nothing")
      ->excludes("--out");
  sweep->add_flag("--dry-run", o->dry_run, "check every case and print the plan and its cost; write nothing");
  sweep->add_flag("--report-only", o->report_only, "gather campaign.json and report.md from the finished cases");
  sweep->add_flag("--retry-failed", o->retry_failed, "run again the cases that failed before");
  sweep->add_option("--throughput", o->throughput,
                    "particle-steps/s per case for the cost estimate (default: measured by a short calibration, or "
                    "by the campaign's finished cases)")
      ->check(CLI::PositiveNumber);
  sweep->callback([o] {
    o->program = this_program();
    const int status = workflow::campaign::run_sweep(*o);
    if (status != 0) std::exit(status);
  });
}};

}  // namespace
}  // namespace sfrdem::app
