#include "sfr/silo_closed_form.hpp"

#include <cmath>
#include <numbers>

namespace sfr {

namespace {

double unbounded(double x, double z, double b, double a) {
  const double spread = std::sqrt(4.0 * b * z);
  if (a == 0.0) return std::exp(-x * x / (spread * spread)) / (std::sqrt(std::numbers::pi) * spread);
  return (std::erf((x + a) / spread) - std::erf((x - a) / spread)) / (4.0 * a);
}

}  // namespace

double parabolic_silo_velocity(double x, double z, double Ls, double orifice_half_width, double wall_half_width) {
  const double b = 0.5 * Ls;
  const double a = orifice_half_width;
  if (!std::isfinite(wall_half_width)) return unbounded(x, z, b, a);
  const double L = wall_half_width;
  // Images at 4kL and 2L + 4kL; |k| up to where the profile has decayed far below rounding.
  const double reach = a + 12.0 * std::sqrt(2.0 * b * z) + 4.0 * L;
  const int images = static_cast<int>(std::ceil(reach / (4.0 * L)));
  double sum = 0.0;
  for (int k = -images; k <= images; ++k) {
    sum += unbounded(x - 4.0 * k * L, z, b, a) + unbounded(2.0 * L - x - 4.0 * k * L, z, b, a);
  }
  return sum;
}

double free_space_point_source(double x, double z, double Ls) {
  const double distance = std::hypot(x, z);
  return std::exp(z / Ls) * std::cyl_bessel_k(0.0, distance / Ls);
}

}  // namespace sfr
