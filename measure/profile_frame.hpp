#pragma once
// The input of the displacement measurement (docs/physics/dem.md §4.4, §5.4): one frame of particle ids
// and positions at a time, with the periodic images needed to unwrap a displacement. A frame is
// captured from a live Simulation ("in situ") or read from a snapshot file; both carry the same
// numbers, so the two routes give identical profiles.
#include "engine/vec3.hpp"

#include <array>
#include <cstdint>
#include <iosfwd>
#include <utility>
#include <vector>

namespace sfrdem {

class Boundaries;
class Simulation;
namespace binary {
class Reader;
}

// Periodic axes of the box [lo, hi) and the wedge 0 <= theta < wedge_angle about the vertical line
// through wedge_centre (wedge_angle 0: no wedge), as in engine/boundaries.hpp.
struct PeriodicImages {
  std::array<bool, 3> periodic{false, false, false};
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();
  double wedge_angle = 0.0;
  Vec3 wedge_centre = Vec3::Zero();  // only x and y matter

  static PeriodicImages of(const Boundaries& boundaries);
  bool has_wedge() const { return wedge_angle > 0.0; }
  double length(int axis) const { return hi[axis] - lo[axis]; }
  // The image of `to` nearest `from`: the wedge rotation by a multiple of wedge_angle that brings
  // its angle closest, then the minimum image along each periodic axis.
  Vec3 nearest_image(const Vec3& from, const Vec3& to) const;
  // Brings a point into [lo, hi) along the periodic axes (the wedge is left alone).
  Vec3 wrapped(Vec3 x) const;
  bool operator==(const PeriodicImages&) const = default;
};

// The angular displacement of a particle between two frames, from the difference `raw` of its polar
// angles (atan2, so defined up to 2 pi) when a wedge of angle wedge_angle (0: none) may have remapped
// it by +-wedge_angle in between: of the candidates raw - turns wedge_angle (turns = -1, 0, 1) taken
// into (-pi, pi], the one smallest in size. For wedge_angle = 2 pi / n this is raw wrapped into
// (-wedge_angle/2, wedge_angle/2]; a wedge angle that does not divide 2 pi is handled too.
struct AngularStep {
  double dtheta = 0.0;
  int turns = 0;  // the remaps undone: the second position is rotated by -turns wedge_angle
};
AngularStep angular_displacement(double raw, double wedge_angle);

struct PositionFrame {
  std::uint64_t step = 0;
  double time = 0.0;
  PeriodicImages images;
  std::vector<std::uint64_t> id;
  std::vector<Vec3> x;
  std::size_t size() const { return id.size(); }
};

// The current ids and positions of every particle (all groups), in slot order.
PositionFrame capture_positions(const Simulation& simulation);

// Slots (in a, in b) of the particles present in both frames, in increasing id. Particles found in
// one frame only (deleted through the orifice, or inserted) are left out. Throws
// std::invalid_argument if an id appears twice in one frame.
std::vector<std::pair<std::uint32_t, std::uint32_t>> match_by_id(const PositionFrame& a, const PositionFrame& b);

void save_frame(std::ostream& out, const PositionFrame& frame);
PositionFrame load_frame(binary::Reader& in);

}  // namespace sfrdem
