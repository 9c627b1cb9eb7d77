#include "sfr/stress_field.hpp"

namespace sfr {

namespace {

// Fourth-order central difference of g along direction e: (-g(2h) + 8g(h) - 8g(-h) + g(-2h)) / 12h.
template <class Function>
auto central_difference(const Function& g, const Eigen::Vector2d& x, const Eigen::Vector2d& e, double h) {
  return ((g(x - 2.0 * h * e) - g(x + 2.0 * h * e)) + 8.0 * (g(x + h * e) - g(x - h * e))) / (12.0 * h);
}

}  // namespace

Eigen::Vector2d balance_residual(const StressField& field, const Eigen::Vector2d& x, double h) {
  const auto sigma = [&](const Eigen::Vector2d& y) -> Eigen::Matrix2d { return field.stress_tensor(y); };
  const Eigen::Matrix2d d1 = central_difference(sigma, x, Eigen::Vector2d::UnitX(), h);
  const Eigen::Matrix2d d2 = central_difference(sigma, x, Eigen::Vector2d::UnitY(), h);
  // (div sigma)_i = d_j sigma_ij
  const Eigen::Vector2d divergence(d1(0, 0) + d2(0, 1), d1(1, 0) + d2(1, 1));
  return divergence - field.body_force(x);
}

Eigen::Vector2d finite_difference_pressure_gradient(const StressField& field, const Eigen::Vector2d& x,
                                                    double h) {
  const auto p = [&](const Eigen::Vector2d& y) { return field.stress(y).p; };
  return {central_difference(p, x, Eigen::Vector2d::UnitX(), h),
          central_difference(p, x, Eigen::Vector2d::UnitY(), h)};
}

}  // namespace sfr
