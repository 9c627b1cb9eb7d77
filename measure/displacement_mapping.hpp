#pragma once
// How the displacement method (measure/displacement_profiles.hpp) turns one particle seen in two
// frames into one sample: the coordinate it is binned by, the coordinate that picks its slices, and
// its value. Two geometries cover the scenes' flows:
//
// * a slab: bins along one box axis, slices along another, the value a velocity component (the
//   silo's -u_z in bins of x, in slices of z);
// * a rotation about a line parallel to a box axis: bins in the distance r from the line, slices
//   along it, the value the angular velocity d(theta)/dt, right-handed about the axis (the Couette
//   cell about its vertical axis; a rotating drum about its horizontal one).
//
// The samples are the thesis's: displacement over the time between the frames, placed at the
// midpoint, each displacement unwrapped across the periodic images of the frames.
#include "measure/profile_frame.hpp"

#include <string>
#include <variant>

namespace sfrdem {

struct SlabMapping {
  int bin_axis = 0;       // x
  int slice_axis = 2;     // z
  int velocity_axis = 2;  // the value is sign x (displacement along this axis) / dt
  double sign = -1.0;     // -1: the silo's downward velocity
  bool operator==(const SlabMapping&) const = default;
};

struct RotationMapping {
  int axis = 2;  // the rotation axis is parallel to this box axis ...
  // ... and passes through the point with these two coordinates along the other two axes, taken in
  // right-handed order (axis z: x then y; axis x: y then z; axis y: z then x).
  double centre_first = 0.0;
  double centre_second = 0.0;
  bool operator==(const RotationMapping&) const = default;
};

using DisplacementMapping = std::variant<SlabMapping, RotationMapping>;

struct DisplacementSample {
  double slice_coordinate = 0.0;
  double bin_coordinate = 0.0;
  double value = 0.0;
};

// Throws std::invalid_argument, naming `who`, for a mapping that cannot hold (an axis outside 0..2,
// a slab whose bins and slices lie along one axis, a sign that is not finite and nonzero).
void check_mapping(const DisplacementMapping& mapping, const std::string& who);
// Throws std::invalid_argument, naming `who`, for frames whose images the mapping cannot unwrap: a
// rotation whose frames are periodic across its axis, or have a wedge that is not about that axis.
void check_images(const DisplacementMapping& mapping, const PeriodicImages& images, const std::string& who);

// The sample of a particle at `a` in the first frame and `b` in the second (as stored), `dt` apart.
DisplacementSample displacement_sample(const DisplacementMapping& mapping, const PeriodicImages& images, const Vec3& a,
                                       const Vec3& b, double dt);

}  // namespace sfrdem
