#pragma once
// `sfrdem study speed-accuracy FILE`: run a study's variants as a campaign (resumable; every variant
// builds its own packing, from the same seed), then judge each against the reference (speed_accuracy_analysis)
// and write speed_accuracy.json, speed_accuracy.csv, the charts (error against cost, log axes, the
// Pareto front) and speed_accuracy.md into the study folder.
#include <string>

namespace sfrdem::workflow {

struct SpeedAccuracyOptions {
  std::string study_file;
  std::string out;          // default results/<study name>
  bool full = false;        // add the study's full_variants
  int jobs = 1;
  int threads = 0;          // per variant; 0: hardware threads / jobs
  double throughput = 0.0;  // for the estimate; 0: measure it
  bool dry_run = false;
  bool report_only = false;
  bool retry_failed = false;
  std::string program;      // the sfrdem binary the variants run with
};

// Exit status: 0 when every variant has ended, finished or stopped by the health check (a failed
// variant is a result: the table names its cause); 130 interrupted (run it again to continue).
int run_speed_accuracy(const SpeedAccuracyOptions& options);

}  // namespace sfrdem::workflow
