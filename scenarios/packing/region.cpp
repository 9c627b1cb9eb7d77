#include "scenarios/packing/region.hpp"

#include <algorithm>
#include <cmath>

namespace sfrdem::scenarios {

double FillRegion::base_area() const {
  if (shape == Shape::box) return (x_hi - x_lo) * (y_hi - y_lo);
  return 0.5 * angle * (r_hi * r_hi - r_lo * r_lo);
}

FillRegion FillRegion::occupied_by(const ParticleStore& p) const {
  if (p.size() == 0) return *this;
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double span[2] = {shape == Shape::box ? p.x[i].x() : std::hypot(p.x[i].x(), p.x[i].y()), p.x[i].y()};
    for (int a = 0; a < 2; ++a) {
      lo[a] = std::min(lo[a], span[a] - p.radius[i]);
      hi[a] = std::max(hi[a], span[a] + p.radius[i]);
    }
  }
  FillRegion r = *this;
  if (shape == Shape::annulus) {
    r.r_lo = std::max(r_lo, lo[0]);
    r.r_hi = std::min(r_hi, hi[0]);
    return r;
  }
  r.x_lo = std::max(x_lo, lo[0]);
  r.x_hi = std::min(x_hi, hi[0]);
  if (!periodic_y) {
    r.y_lo = std::max(y_lo, lo[1]);
    r.y_hi = std::min(y_hi, hi[1]);
  }
  return r;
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
