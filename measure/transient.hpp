#pragma once
// Where the start-up transient of a run ends. A sheared bed takes hundreds of tau to forget its
// packing (the thesis discards t < 500 tau at omega = 0.01 for a slow migration away from the rotating
// wall), and a window that starts inside the transient biases everything measured over it.
//
// MSER (White, Simulation 69, 323, 1997): given a quantity measured in consecutive blocks of time,
// drop the first d blocks where d minimises the squared standard error of the mean of the rest,
// sum_{i >= d} (y_i - mean_d)^2 / (n - d)^2, over d <= n / 2. A drift that is still going on at the
// end of the series is not a transient; `settled` says whether the kept part shows none.
#include <vector>

namespace sfrdem::measure {

struct TransientCut {
  int first_kept = 0;            // index of the first block after the transient
  int kept = 0;                  // finite blocks kept
  double mean = 0.0;             // of the kept blocks
  double standard_error = 0.0;   // of that mean, from the kept blocks' scatter (blocks taken as independent)
  double trend = 0.0;            // least-squares slope of the kept blocks, per block
  double trend_error = 0.0;
  bool settled = false;          // |trend| within 2 trend errors over the kept blocks
};

// Non-finite entries (a block where the quantity could not be measured) are skipped but keep their
// place in time. Throws std::invalid_argument for fewer than four finite entries.
TransientCut detect_transient(const std::vector<double>& series);

}  // namespace sfrdem::measure
