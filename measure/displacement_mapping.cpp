#include "measure/displacement_mapping.hpp"

#include <cmath>
#include <stdexcept>

namespace sfrdem {

namespace {

bool is_axis(int a) { return a >= 0 && a <= 2; }

// The two axes across a rotation axis, in right-handed order.
int first_across(int axis) { return (axis + 1) % 3; }
int second_across(int axis) { return (axis + 2) % 3; }

DisplacementSample slab_sample(const SlabMapping& m, const PeriodicImages& images, const Vec3& a, const Vec3& b_stored,
                               double dt) {
  const Vec3 b = images.nearest_image(a, b_stored);
  const Vec3 midpoint = images.wrapped(0.5 * (a + b));
  return {midpoint[m.slice_axis], midpoint[m.bin_axis], m.sign * (b[m.velocity_axis] - a[m.velocity_axis]) / dt};
}

DisplacementSample rotation_sample(const RotationMapping& m, const PeriodicImages& images, const Vec3& a, const Vec3& b,
                                   double dt) {
  const int k = m.axis, p = first_across(k), q = second_across(k);
  const double ap = a[p] - m.centre_first, aq = a[q] - m.centre_second;
  const double bp = b[p] - m.centre_first, bq = b[q] - m.centre_second;
  // Crossing theta = +-pi, or a wedge face (where the engine remaps by the wedge angle), is undone.
  const double dtheta = angular_displacement(std::atan2(bq, bp) - std::atan2(aq, ap), images.wedge_angle).dtheta;
  const double r_mid = 0.5 * (std::hypot(ap, aq) + std::hypot(bp, bq));
  // Only a periodic axis along the rotation axis changes that coordinate between images.
  double bk = b[k];
  if (images.periodic[k]) bk -= images.length(k) * std::round((bk - a[k]) / images.length(k));
  double along = 0.5 * (a[k] + bk);
  if (images.periodic[k]) {
    Vec3 on_axis = Vec3::Zero();
    on_axis[k] = along;
    along = images.wrapped(on_axis)[k];
  }
  return {along, r_mid, dtheta / dt};
}

}  // namespace

void check_mapping(const DisplacementMapping& mapping, const std::string& who) {
  if (const auto* slab = std::get_if<SlabMapping>(&mapping)) {
    if (!is_axis(slab->bin_axis) || !is_axis(slab->slice_axis) || !is_axis(slab->velocity_axis))
      throw std::invalid_argument(who + ": a slab's axes must be 0 (x), 1 (y) or 2 (z)");
    if (slab->bin_axis == slab->slice_axis)
      throw std::invalid_argument(who + ": a slab's bins and slices must lie along different axes");
    if (!std::isfinite(slab->sign) || slab->sign == 0.0)
      throw std::invalid_argument(who + ": a slab's velocity sign must be finite and nonzero");
  } else if (!is_axis(std::get<RotationMapping>(mapping).axis)) {
    throw std::invalid_argument(who + ": a rotation axis must be 0 (x), 1 (y) or 2 (z)");
  }
}

void check_images(const DisplacementMapping& mapping, const PeriodicImages& images, const std::string& who) {
  const auto* rotation = std::get_if<RotationMapping>(&mapping);
  if (!rotation) return;
  // An angle about the axis has no minimum image across a periodic axis: refuse rather than guess.
  for (const int across : {first_across(rotation->axis), second_across(rotation->axis)})
    if (images.periodic[across])
      throw std::invalid_argument(who + ": the frames are periodic along " + std::string(1, "xyz"[across]) +
                                  ", across the rotation axis, where an angle cannot be unwrapped");
  if (!images.has_wedge()) return;
  // The engine's wedge turns about a vertical line.
  if (rotation->axis != 2)
    throw std::invalid_argument(who + ": the frames' wedge turns about the vertical, not about the rotation axis");
  if (images.wedge_centre.x() != rotation->centre_first || images.wedge_centre.y() != rotation->centre_second)
    throw std::invalid_argument(who + ": the wedge is centred on (" + std::to_string(images.wedge_centre.x()) + ", " +
                                std::to_string(images.wedge_centre.y()) + "), not on the cell axis");
}

DisplacementSample displacement_sample(const DisplacementMapping& mapping, const PeriodicImages& images, const Vec3& a,
                                       const Vec3& b, double dt) {
  if (const auto* slab = std::get_if<SlabMapping>(&mapping)) return slab_sample(*slab, images, a, b, dt);
  return rotation_sample(std::get<RotationMapping>(mapping), images, a, b, dt);
}

}  // namespace sfrdem
