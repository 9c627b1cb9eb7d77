#pragma once
// Places non-overlapping spheres of one diameter at random: a hash grid of the spheres placed (or
// already present) answers "does a sphere here overlap any other" in constant time.
#include "engine/vec3.hpp"

#include <unordered_map>
#include <vector>

namespace sfrdem::scenarios {

class SpherePlacer {
 public:
  explicit SpherePlacer(double diameter) : diameter_(diameter) {}
  // y wraps with this period (0: it does not).
  void set_periodic_y(double lo, double length) {
    y_lo_ = lo;
    y_length_ = length;
  }
  void add(const Vec3& x);
  bool free_at(const Vec3& x) const;  // no sphere within one diameter
  std::size_t size() const { return count_; }

 private:
  struct Key {
    long long ix, iy, iz;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      return static_cast<std::size_t>(k.ix * 73856093LL ^ k.iy * 19349663LL ^ k.iz * 83492791LL);
    }
  };
  Key key(const Vec3& x) const;
  bool free_of_images_at(const Vec3& x) const;
  double diameter_;
  double y_lo_ = 0.0, y_length_ = 0.0;
  std::unordered_map<Key, std::vector<Vec3>, KeyHash> cells_;
  std::size_t count_ = 0;
};

}  // namespace sfrdem::scenarios
