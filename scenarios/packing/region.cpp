#include "scenarios/packing/region.hpp"

#include <cmath>

namespace sfrdem::scenarios {

double FillRegion::base_area() const {
  if (shape == Shape::box) return (x_hi - x_lo) * (y_hi - y_lo);
  return 0.5 * angle * (r_hi * r_hi - r_lo * r_lo);
}

Vec3 FillRegion::random_point(Random& random, double margin) const {
  const double z = random.uniform(z_lo + margin, z_hi - margin);
  if (shape == Shape::box) {
    const double y_margin = periodic_y ? 0.0 : margin;
    const double y = random.uniform(y_lo + y_margin, y_hi - y_margin);
    return Vec3(random.uniform(x_lo + margin, x_hi - margin), y, z);
  }
  // Uniform in area: r^2 uniform. A full ring needs no angular margin.
  while (true) {
    const double r = std::sqrt(random.uniform((r_lo + margin) * (r_lo + margin), (r_hi - margin) * (r_hi - margin)));
    const double theta = random.uniform(0.0, angle);
    const bool ring = angle >= 2.0 * M_PI;
    // The sphere must clear both wedge faces: its centre's distance to a face is r sin(angle to face).
    if (ring || (r * std::sin(std::min(theta, 0.5 * M_PI)) > margin &&
                 r * std::sin(std::min(angle - theta, 0.5 * M_PI)) > margin))
      return Vec3(r * std::cos(theta), r * std::sin(theta), z);
  }
}

bool FillRegion::contains(const Vec3& x) const {
  if (x.z() < z_lo || x.z() > z_hi) return false;
  if (shape == Shape::box) return x.x() >= x_lo && x.x() <= x_hi && x.y() >= y_lo && x.y() <= y_hi;
  const double r = std::hypot(x.x(), x.y());
  double theta = std::atan2(x.y(), x.x());
  if (theta < 0) theta += 2.0 * M_PI;
  return r >= r_lo && r <= r_hi && (angle >= 2.0 * M_PI || theta < angle);
}

}  // namespace sfrdem::scenarios
