#pragma once
// A straight line through points with errors, y = intercept + slope x, by weighted least squares: the
// trend of a campaign (the half-width against friction, db/dmu_c) with its uncertainty. When the points
// scatter about the line more than their errors allow (chi^2 / dof > 1), the errors of the line are
// scaled up by the Birge ratio sqrt(chi^2 / dof), never down.
#include <vector>

namespace sfrdem::measure {

struct WeightedLineFit {
  double slope = 0.0;
  double slope_error = 0.0;
  double intercept = 0.0;
  double intercept_error = 0.0;
  double chi2 = 0.0;
  int dof = 0;                // points - 2
  double birge_ratio = 1.0;   // sqrt(chi2 / dof); 1 for two points
  double consistency_p = 1.0; // P(chi^2_dof >= chi2)
  int points = 0;
};

// Points with a non-finite coordinate or a non-positive error are left out. Throws
// std::invalid_argument when the sizes differ or fewer than two distinct x remain.
WeightedLineFit fit_weighted_line(const std::vector<double>& x, const std::vector<double>& y,
                                  const std::vector<double>& sigma);

}  // namespace sfrdem::measure
