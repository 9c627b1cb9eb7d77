#pragma once
// Periodic boundaries: Cartesian periodic axes, and the rotationally periodic wedge of an annulus
// (docs/physics/dem.md §6.4). No ghost particles are stored: a pair across a boundary is a neighbour-list
// entry whose partner is seen through an image transform x' = R x + t, fixed between rebuilds.
// Particles are brought back into the primary domain only at neighbour rebuilds.
#include "engine/vec3.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace sfrdem {

// The least distance allowed between a particle and its own periodic image: twice the interaction
// range (the largest diameter plus the neighbour skin), so that no pair is seen through two images.
// The engine refuses a state that breaks it; scenes check their geometry against it up front.
inline double minimum_allowed_image_distance(double max_diameter, double skin) { return 2.0 * (max_diameter + skin); }

struct ImageTransform {
  Mat3 rotation = Mat3::Identity();
  Vec3 shift = Vec3::Zero();  // x' = rotation * x + shift
  bool rotates = false;
  Vec3 apply(const Vec3& x) const { return rotates ? Vec3(rotation * x + shift) : Vec3(x + shift); }
  Vec3 rotate(const Vec3& a) const { return rotates ? Vec3(rotation * a) : a; }
  Vec3 unrotate(const Vec3& a) const { return rotates ? Vec3(rotation.transpose() * a) : a; }
};

// Which coordinate the engine cuts into blocks of tasks (see engine/block_layout.hpp).
enum class BlockCoordinate { x = 0, y = 1, z = 2, radial = 3 };

class Boundaries {
 public:
  Boundaries();

  // Periodic along the flagged axes of the box [lo, hi).
  void set_periodic_box(const Vec3& lo, const Vec3& hi, std::array<bool, 3> periodic);
  // A wedge 0 <= theta < angle about the vertical axis through `centre` (x, y); angle in (0, 2 pi).
  // May be combined with a periodic z axis only.
  void set_wedge(double angle, const Vec3& centre);

  bool periodic(int axis) const { return periodic_[axis]; }
  bool has_wedge() const { return wedge_angle_ > 0.0; }
  double wedge_angle() const { return wedge_angle_; }
  const Vec3& wedge_centre() const { return wedge_centre_; }
  const Vec3& lo() const { return lo_; }
  const Vec3& hi() const { return hi_; }
  bool any() const { return has_wedge() || periodic_[0] || periodic_[1] || periodic_[2]; }

  // transforms()[0] is the identity; at most 32 codes (they are packed into 5 bits).
  const std::vector<ImageTransform>& transforms() const { return transforms_; }
  const ImageTransform& transform(int code) const { return transforms_[code]; }

  // Brings a particle back into the primary domain: position, velocity and spin. Returns the code of
  // the transform applied (0 when the particle was inside), so that histories can be rotated alike.
  int remap(Vec3& x, Vec3& v, Vec3& omega) const;

  // Appends the codes of the images of x that lie within `reach` of the primary domain.
  void image_codes(const Vec3& x, double reach, std::vector<std::uint8_t>& codes) const;

  // Smallest distance between a point and its own images (self-interaction must be impossible).
  double minimum_image_distance_at(double radius_from_axis) const;

 private:
  int code_for(int angular, int sx, int sy, int sz) const;
  void rebuild_transforms();

  std::array<bool, 3> periodic_{false, false, false};
  Vec3 lo_ = Vec3::Zero();
  Vec3 hi_ = Vec3::Zero();
  double wedge_angle_ = 0.0;
  Vec3 wedge_centre_ = Vec3::Zero();
  std::vector<ImageTransform> transforms_;
  std::array<int, 81> code_table_{};  // (angular, sx, sy, sz) each in {-1,0,1} -> code, -1 if unused
};

}  // namespace sfrdem
