#pragma once
// Independent replicas of one case (the same scene from other seeds) combined into one value, and
// the check that each run's own error is honest: if the replicas scatter more than their errors
// allow, the errors are scaled up by the Birge ratio sqrt(chi^2 / (R - 1)) (never down).
#include <vector>

namespace sfrdem::measure {

struct ReplicaEstimate {
  int replicas = 0;
  double mean = 0.0;            // unweighted: replicas of equal cost are equal samples
  double within_error = 0.0;    // from the runs' own errors: sqrt(sum sigma_i^2) / R
  double scatter_error = 0.0;   // from the scatter: sample std / sqrt(R); NaN for one replica
  double chi2 = 0.0;            // sum ((x_i - mean) / sigma_i)^2
  double birge_ratio = 1.0;     // sqrt(chi2 / (R - 1)); 1 for one replica
  double consistency_p = 1.0;   // P(chi^2_{R-1} >= chi2): small when the errors are too small
  double standard_error = 0.0;  // within_error * max(1, birge_ratio)
};

// Values and their standard errors, one per replica (non-finite entries are left out). Throws
// std::invalid_argument when the sizes differ or no replica has a finite value and positive error.
ReplicaEstimate combine_replicas(const std::vector<double>& values, const std::vector<double>& errors);

// The upper tail of the chi^2 distribution with k degrees of freedom, P(X >= x).
double chi2_upper_tail(double x, int k);

}  // namespace sfrdem::measure
