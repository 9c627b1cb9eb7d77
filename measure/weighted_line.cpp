#include "measure/weighted_line.hpp"

#include "measure/replicas.hpp"

#include <cmath>
#include <stdexcept>

namespace sfrdem::measure {

WeightedLineFit fit_weighted_line(const std::vector<double>& x, const std::vector<double>& y,
                                  const std::vector<double>& sigma) {
  if (x.size() != y.size() || x.size() != sigma.size())
    throw std::invalid_argument("weighted line: x, y and their errors must have the same length");
  double sw = 0, sx = 0, sy = 0;
  std::vector<std::size_t> used;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(sigma[i]) || !(sigma[i] > 0.0)) continue;
    const double w = 1.0 / (sigma[i] * sigma[i]);
    sw += w;
    sx += w * x[i];
    sy += w * y[i];
    used.push_back(i);
  }
  // Centred sums, for accuracy when x is far from zero.
  const double xm = used.empty() ? 0.0 : sx / sw, ym = used.empty() ? 0.0 : sy / sw;
  double sxx = 0, sxy = 0;
  for (const std::size_t i : used) {
    const double w = 1.0 / (sigma[i] * sigma[i]);
    sxx += w * (x[i] - xm) * (x[i] - xm);
    sxy += w * (x[i] - xm) * (y[i] - ym);
  }
  if (used.size() < 2 || !(sxx > 0.0))
    throw std::invalid_argument("weighted line: needs at least two points with distinct x and positive errors");
  WeightedLineFit f;
  f.points = static_cast<int>(used.size());
  f.slope = sxy / sxx;
  f.intercept = ym - f.slope * xm;
  f.slope_error = std::sqrt(1.0 / sxx);
  f.intercept_error = std::sqrt(1.0 / sw + xm * xm / sxx);
  for (const std::size_t i : used) {
    const double r = (y[i] - f.intercept - f.slope * x[i]) / sigma[i];
    f.chi2 += r * r;
  }
  f.dof = f.points - 2;
  if (f.dof > 0) {
    f.birge_ratio = std::sqrt(f.chi2 / f.dof);
    f.consistency_p = chi2_upper_tail(f.chi2, f.dof);
    const double scale = std::max(1.0, f.birge_ratio);
    f.slope_error *= scale;
    f.intercept_error *= scale;
  }
  return f;
}

}  // namespace sfrdem::measure
