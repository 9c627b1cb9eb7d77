#include "measure/transient.hpp"

#include <cmath>
#include <stdexcept>

namespace sfrdem::measure {

TransientCut detect_transient(const std::vector<double>& series) {
  const int n = static_cast<int>(series.size());
  int finite = 0;
  for (const double y : series) finite += std::isfinite(y) ? 1 : 0;
  if (finite < 4) throw std::invalid_argument("transient detection: needs at least four measured blocks");
  TransientCut cut;
  double best = INFINITY;
  for (int d = 0; d <= n / 2; ++d) {
    double sum = 0.0;
    int k = 0;
    for (int i = d; i < n; ++i)
      if (std::isfinite(series[i])) sum += series[i], ++k;
    if (k < 2) continue;
    const double mean = sum / k;
    double squares = 0.0;
    for (int i = d; i < n; ++i)
      if (std::isfinite(series[i])) squares += (series[i] - mean) * (series[i] - mean);
    const double statistic = squares / (static_cast<double>(k) * k);
    if (statistic < best) {
      best = statistic;
      cut.first_kept = d;
    }
  }
  // The kept blocks: their mean with its error, and their trend against the block index.
  double sx = 0, sy = 0;
  for (int i = cut.first_kept; i < n; ++i)
    if (std::isfinite(series[i])) sx += i, sy += series[i], ++cut.kept;
  const double xm = sx / cut.kept;
  cut.mean = sy / cut.kept;
  double sxx = 0, sxy = 0, syy = 0;
  for (int i = cut.first_kept; i < n; ++i)
    if (std::isfinite(series[i])) {
      sxx += (i - xm) * (i - xm);
      sxy += (i - xm) * (series[i] - cut.mean);
      syy += (series[i] - cut.mean) * (series[i] - cut.mean);
    }
  cut.standard_error = std::sqrt(syy / (cut.kept - 1) / cut.kept);
  cut.trend = sxx > 0.0 ? sxy / sxx : 0.0;
  const double residual = cut.kept > 2 ? std::max(0.0, syy - cut.trend * sxy) / (cut.kept - 2) : NAN;
  cut.trend_error = sxx > 0.0 ? std::sqrt(residual / sxx) : NAN;
  cut.settled = !(std::abs(cut.trend) > 2.0 * cut.trend_error);
  return cut;
}

}  // namespace sfrdem::measure
