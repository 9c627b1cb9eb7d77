#pragma once
// Walls are contact partners of infinite radius and mass (docs/physics/dem.md §2.6), each with its own
// contact coefficients, its own tangential history per particle, and optional prescribed motion.
#include "engine/contact_kernel.hpp"
#include "engine/contact_law.hpp"
#include "engine/particle_store.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>
#include <vector>

namespace sfrdem {

// Rigid motion of a wall: its points move with velocity + angular_velocity x (point - axis_point).
// Rotation is allowed only about the wall's axis of symmetry, so the shape never changes.
struct WallMotion {
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
  Vec3 axis_point = Vec3::Zero();
  Vec3 velocity_at(const Vec3& point) const { return velocity + angular_velocity.cross(point - axis_point); }
};

// One wall contact found for a particle: the geometry for the contact kernel, the wall's velocity at
// the contact point, and which of the wall's history slots it uses.
struct WallContact {
  ContactGeometry geometry;
  Vec3 wall_velocity;
  int slot;
};

// A plane through `point` with unit `normal`; it acts on both sides within one radius (as LAMMPS's
// wall/gran planes do). It may have a hole: a slot |(q - hole_centre) . slot_across| < hole_half_width
// running across the whole plane, or a circle |q - hole_centre| < hole_radius, q being the centre's
// projection. Over the hole the particle touches the rim (its own history slot, slot 1).
struct PlaneWall {
  enum class Hole { none, slot, circle };
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  Hole hole = Hole::none;
  Vec3 hole_centre = Vec3::Zero();
  Vec3 slot_across = Vec3::UnitX();
  double hole_half_width = 0.0;  // slot
  double hole_radius = 0.0;      // circle
  bool hole_open = true;         // a closed hole is solid plane (a silo orifice before the drain)

  int slots() const { return hole == Hole::none ? 1 : 2; }
  double height(const Vec3& x, const Vec3& displacement) const { return (x - (point + displacement)).dot(normal); }
  // Whether a sphere of radius `reach` at x may touch the wall: the rim lies in the plane, so nothing
  // farther than `reach` from the plane can.
  bool within_reach(const Vec3& x, double reach, const Vec3& displacement) const {
    return !(std::fabs(height(x, displacement)) > reach);
  }
  bool find_contact(const Vec3& x, double radius, const Vec3& displacement, WallContact& out) const {
    const double h = height(x, displacement);
    if (std::fabs(h) > radius) return false;
    return find_near_contact(x, radius, h, displacement, out);
  }

 private:
  bool find_near_contact(const Vec3& x, double radius, double h, const Vec3& displacement, WallContact& out) const;
};

// A cylinder of radius `radius` about the line through `axis_point` along unit `axis`, touched from
// inside, from outside or from both sides (LAMMPS's zcylinder is two-sided). For the Hertz factor its
// surface counts as a sphere of radius -2R (inside) or 2R (outside), as LAMMPS 20220106 does.
struct CylinderWall {
  enum class Side { inside, outside, both };
  Vec3 axis_point = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();
  double radius = 1.0;
  Side side = Side::both;

  int slots() const { return 1; }
  Vec3 radial(const Vec3& x, const Vec3& displacement) const {
    const Vec3 rel = x - (axis_point + displacement);
    return rel - rel.dot(axis) * axis;
  }
  // Whether a sphere of radius `reach` at x may touch the surface, compared in squares so that the
  // far ones cost no square root. The margin of 1e-9 leaves every case that rounding could decide
  // either way to the exact test.
  bool within_reach_radially(const Vec3& radial, double reach) const {
    const double rho_squared = radial.squaredNorm();
    const double outer = radius + reach, inner = std::max(radius - reach, 0.0);
    return !(rho_squared > (1.0 + 1e-9) * outer * outer || rho_squared < (1.0 - 1e-9) * inner * inner);
  }
  bool within_reach(const Vec3& x, double reach, const Vec3& displacement) const {
    return within_reach_radially(radial(x, displacement), reach);
  }
  bool find_contact(const Vec3& x, double radius, const Vec3& displacement, WallContact& out) const {
    const Vec3 r = radial(x, displacement);
    if (!within_reach_radially(r, radius)) return false;
    return find_near_contact(r, radius, out);
  }

 private:
  bool find_near_contact(const Vec3& radial, double radius, WallContact& out) const;
};

using WallShape = std::variant<PlaneWall, CylinderWall>;

struct Wall {
  std::string name;
  WallShape shape;
  ContactCoefficients coefficients;  // in the law's own (LAMMPS) normalisation
  WallMotion motion;
  bool enabled = true;  // a disabled wall touches nothing (a wall a scene puts in place later)
  bool acts_on_mobile = true;
  bool acts_on_driven = false;
  int first_slot = 0;  // into the per-particle wall history, set by the simulation

  int slots() const { return std::visit([](const auto& s) { return s.slots(); }, shape); }
  // The wall's bits in a particle's wall-history mask (one per history slot).
  std::uint32_t history_bits() const { return ((1u << slots()) - 1u) << first_slot; }
  // Whether the wall touches particles of group g when enabled.
  bool acts_on_group(Group g) const {
    return g == Group::mobile ? acts_on_mobile : (g == Group::driven ? acts_on_driven : false);
  }
  bool acts_on(Group g) const { return enabled && acts_on_group(g); }
};

// Throws std::invalid_argument when a wall's shape or motion is inconsistent (zero normal, rotation
// about an axis that is not the wall's own, a hole wider than can be told apart from no wall, ...).
void validate_wall(const Wall& wall);

}  // namespace sfrdem
