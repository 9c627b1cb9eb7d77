#include "scenarios/packing/sphere_placer.hpp"

#include <cmath>

namespace sfrdem::scenarios {

SpherePlacer::Key SpherePlacer::key(const Vec3& x) const {
  return {static_cast<long long>(std::floor(x.x() / diameter_)), static_cast<long long>(std::floor(x.y() / diameter_)),
          static_cast<long long>(std::floor(x.z() / diameter_))};
}

void SpherePlacer::add(const Vec3& x) {
  cells_[key(x)].push_back(x);
  ++count_;
}

bool SpherePlacer::free_at(const Vec3& x) const {
  if (!free_of_images_at(x)) return false;
  if (y_length_ > 0.0) {
    // Neighbours across the periodic faces are seen at y -+ L.
    if (x.y() - y_lo_ < diameter_ && !free_of_images_at(x + Vec3(0, y_length_, 0))) return false;
    if (y_lo_ + y_length_ - x.y() < diameter_ && !free_of_images_at(x - Vec3(0, y_length_, 0))) return false;
  }
  return true;
}

bool SpherePlacer::free_of_images_at(const Vec3& x) const {
  const Key k = key(x);
  const double d2 = diameter_ * diameter_;
  for (long long dz = -1; dz <= 1; ++dz)
    for (long long dy = -1; dy <= 1; ++dy)
      for (long long dx = -1; dx <= 1; ++dx) {
        const auto it = cells_.find({k.ix + dx, k.iy + dy, k.iz + dz});
        if (it == cells_.end()) continue;
        for (const Vec3& y : it->second)
          if ((x - y).squaredNorm() < d2) return false;
      }
  return true;
}

}  // namespace sfrdem::scenarios
