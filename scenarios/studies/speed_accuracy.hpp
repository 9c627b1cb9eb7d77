#pragma once
// `sfrdem study speed-accuracy FILE`: run a study's variants as a campaign (resumable, packings
// shared where the variants allow), then judge each against the reference (speed_accuracy_analysis)
// and write speed_accuracy.json, speed_accuracy.csv, the charts (error against cost, log axes, the
// Pareto front) and speed_accuracy.md into the study folder.
#include <string>

namespace sfrdem::scenarios {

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

// Exit status as `sfrdem sweep`'s: 0 all finished, 130 interrupted, 3 a variant failed (the chart is
// still drawn from the variants that finished).
int run_speed_accuracy(const SpeedAccuracyOptions& options);

}  // namespace sfrdem::scenarios
