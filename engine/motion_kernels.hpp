#pragma once
// The per-particle halves of a velocity Verlet step (LAMMPS fix nve/sphere), for the loops over a
// block: the second half of one step and the first half of the next may run in one loop
// (Simulation::run), and must then give exactly the bits of two separate loops, so both use these.
// Each half is written once, over a lane type T: one particle (double) or four (Lanes4, GCC's
// portable vectors, which every CPU path compiles to its own instructions). A lane does exactly the
// scalar arithmetic, so the four-particle loop gives the bits of the one-particle loop on every path.
// Four at a time by hand: GCC vectorises the interleaved x, y, z of the particle arrays poorly by
// itself (measured 8..14 % slower than scalar on the side-by-side cases), so the loads and stores
// below turn four particles' vectors into three lanes of x, y and z with explicit shuffles.
// Forced inline: called out of line, they keep the loop around them scalar.
#include "engine/particle_store.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace sfrdem {

// The particle arrays as flat doubles: x, y, z of slot i at 3i.
struct MotionArrays {
  double* x;
  double* v;
  double* omega;
  double* f;
  double* torque;
  const double* inv_mass;
  const double* mass;
  const double* radius;
  const Group* group;
  const double* x_built;  // positions at the last rebuild

  MotionArrays(ParticleStore& p, const std::vector<Vec3>& x_at_build)
      : x(flat(p.x)), v(flat(p.v)), omega(flat(p.omega)), f(flat(p.f)), torque(flat(p.torque)),
        inv_mass(p.inv_mass.data()), mass(p.mass.data()), radius(p.radius.data()), group(p.group.data()),
        x_built(reinterpret_cast<const double*>(x_at_build.data())) {}

 private:
  static double* flat(std::vector<Vec3>& a) { return reinterpret_cast<double*>(a.data()); }
};

// Four particles' values, and the masks that select between them (all bits set: true).
using Lanes4 = double __attribute__((vector_size(32)));
using Mask4 = std::int64_t __attribute__((vector_size(32)));

// A lane type's mask type: what comparing two of its values gives.
template <class T> struct LaneTraits;
template <> struct LaneTraits<double> {
  using Mask = bool;
  using Group = std::int64_t;
};
template <> struct LaneTraits<Lanes4> {
  using Mask = Mask4;
  using Group = Mask4;
};

inline double select(bool c, double a, double b) { return c ? a : b; }
inline Lanes4 select(Mask4 c, Lanes4 a, Lanes4 b) { return c ? a : b; }
inline bool lanes_and(bool a, bool b) { return a & b; }
inline Mask4 lanes_and(Mask4 a, Mask4 b) { return a & b; }

// Loads and stores of the lanes. A vector of slot i is x, y, z at 3i; four slots' vectors are
// a = (x0 y0 z0 x1), b = (y1 z1 x2 y2), c = (z2 x3 y3 z3) in memory.
inline void load_vectors(const double* p, double (&out)[3]) { out[0] = p[0], out[1] = p[1], out[2] = p[2]; }
inline void store_vectors(double* p, const double (&in)[3]) { p[0] = in[0], p[1] = in[1], p[2] = in[2]; }
inline void load_vectors(const double* p, Lanes4 (&out)[3]) {
  Lanes4 a, b, c;
  std::memcpy(&a, p, sizeof a);
  std::memcpy(&b, p + 4, sizeof b);
  std::memcpy(&c, p + 8, sizeof c);
  out[0] = __builtin_shuffle(__builtin_shuffle(a, b, Mask4{0, 3, 6, 6}), c, Mask4{0, 1, 2, 5});
  out[1] = __builtin_shuffle(__builtin_shuffle(a, b, Mask4{1, 4, 7, 7}), c, Mask4{0, 1, 2, 6});
  out[2] = __builtin_shuffle(__builtin_shuffle(a, b, Mask4{2, 5, 5, 5}), c, Mask4{0, 1, 4, 7});
}
inline void store_vectors(double* p, const Lanes4 (&in)[3]) {
  const Lanes4 a = __builtin_shuffle(__builtin_shuffle(in[0], in[1], Mask4{0, 4, 1, 1}), in[2], Mask4{0, 1, 4, 2});
  const Lanes4 b = __builtin_shuffle(__builtin_shuffle(in[1], in[2], Mask4{1, 5, 1, 2}), in[0], Mask4{0, 1, 6, 3});
  const Lanes4 c = __builtin_shuffle(__builtin_shuffle(in[2], in[0], Mask4{2, 7, 2, 3}), in[1], Mask4{0, 1, 7, 3});
  std::memcpy(p, &a, sizeof a);
  std::memcpy(p + 4, &b, sizeof b);
  std::memcpy(p + 8, &c, sizeof c);
}
inline void load_values(const double* p, double& out) { out = *p; }
inline void store_values(double* p, double in) { *p = in; }
inline void load_values(const double* p, Lanes4& out) { std::memcpy(&out, p, sizeof out); }
inline void store_values(double* p, const Lanes4& in) { std::memcpy(p, &in, sizeof in); }

// A particle's group widened to the width of a double, so that it selects among doubles in lanes
// as wide as theirs.
inline std::int64_t wide_group(const MotionArrays& a, std::size_t i) { return static_cast<std::int64_t>(a.group[i]); }
inline void load_groups(const MotionArrays& a, std::size_t i, std::int64_t& out) { out = wide_group(a, i); }
inline void load_groups(const MotionArrays& a, std::size_t i, Mask4& out) {
  out = Mask4{wide_group(a, i), wide_group(a, i + 1), wide_group(a, i + 2), wide_group(a, i + 3)};
}
constexpr std::int64_t kWideMobile = static_cast<std::int64_t>(Group::mobile);
constexpr std::int64_t kWideFrozen = static_cast<std::int64_t>(Group::frozen);
constexpr std::int64_t kWideDriven = static_cast<std::int64_t>(Group::driven);

// One lane's worth of a block's particles: the state the two halves read and write.
template <class T>
struct MotionLanes {
  using Group = typename LaneTraits<T>::Group;
  Group group;
  T mass, inv_mass, radius;
  T x[3], v[3], omega[3], f[3], torque[3];

  void load(const MotionArrays& a, std::size_t i) {
    load_groups(a, i, group);
    load_values(a.mass + i, mass);
    load_values(a.inv_mass + i, inv_mass);
    load_values(a.radius + i, radius);
    load_vectors(a.x + 3 * i, x);
    load_vectors(a.v + 3 * i, v);
    load_vectors(a.omega + 3 * i, omega);
    load_vectors(a.f + 3 * i, f);
    load_vectors(a.torque + 3 * i, torque);
  }
  void store(const MotionArrays& a, std::size_t i) const {
    store_vectors(a.x + 3 * i, x);
    store_vectors(a.v + 3 * i, v);
    store_vectors(a.omega + 3 * i, omega);
    store_vectors(a.f + 3 * i, f);
    store_vectors(a.torque + 3 * i, torque);
  }
};

struct FirstHalf {
  double dt;
  double dtf;        // the half kick's dt / 2
  double dtfrotate;  // dtf / (2/5)
  bool verlet;       // false: symplectic Euler, which drifts without a kick
};

// The first half of a step: a mobile particle is kicked (velocity Verlet only) and moved, frozen ones
// keep their velocity (their contacts see it) but never move; forces are cleared for the next sum.
// Returns the squared displacement since the last rebuild (x_built: the lanes' positions then), 0 for
// driven particles (placed afterwards).
//
// The kernels select coefficients, not results (a particle that is not kicked gets v + 0 f), and
// write every component out. A selected coefficient rounds the update exactly as the unconditional
// one, and v + 0 f is v (for finite f; a NaN is reported by the health check anyway, and -0 may
// become +0). Every value is computed in every lane and then selected, so that four lanes run
// without branches; an unselected value is never used.
template <class T>
[[gnu::always_inline]] inline T begin_lanes(MotionLanes<T>& p, const T (&x_built)[3], const FirstHalf& h) {
  const auto moves = p.group == kWideMobile;
  const T kick = h.verlet ? select(moves, h.dtf * p.inv_mass, T{}) : T{};
  const T kick_rotate = h.verlet ? select(moves, h.dtfrotate / (p.radius * p.radius * p.mass), T{}) : T{};
  const T drift = select(moves, T{} + h.dt, T{});
  for (int c = 0; c < 3; ++c) {
    p.v[c] = p.v[c] + kick * p.f[c];
    p.omega[c] = p.omega[c] + kick_rotate * p.torque[c];
    p.x[c] = p.x[c] + drift * p.v[c];
    p.f[c] = T{};
    p.torque[c] = T{};
  }
  const T d0 = p.x[0] - x_built[0], d1 = p.x[1] - x_built[1], d2 = p.x[2] - x_built[2];
  const T squared = ((0.0 + d0 * d0) + d1 * d1) + d2 * d2;  // in the order of a loop over them
  return select(p.group == kWideDriven, T{}, squared);
}

struct SecondHalf {
  double g[3];       // gravity
  double dtf;        // dt / 2 (velocity Verlet) or dt (symplectic Euler)
  double dtfrotate;  // dtf / (2/5)
  double drag;       // viscous drag rate on mobile particles
  bool integrate;    // false for the set-up force call: forces only
};

// What the health check tallies per particle after the kick.
template <class T>
struct LaneTally {
  T kinetic_energy;  // mobile particles only
  T speed_squared;   // mobile particles only
  typename LaneTraits<T>::Mask non_finite;  // NaN or infinity in position or velocity (it spreads into the speed)
};

inline bool non_finite_lanes(double s) { return !std::isfinite(s); }
inline Mask4 non_finite_lanes(Lanes4 s) {
  const Lanes4 d = s - s;  // 0 for a finite value, NaN for an infinite one or NaN
  return d != d;
}

// The second half of a step: gravity on all but frozen particles (whose forces are dropped), drag and
// the kick on mobile ones. Coefficients selected, as in begin_lanes; a frozen particle's force is 0
// times the sum, plus 0 so that it reads +0 in dumps, never -0.
template <class T>
[[gnu::always_inline]] inline LaneTally<T> end_lanes(MotionLanes<T>& p, const SecondHalf& h) {
  const auto mobile = p.group == kWideMobile;
  const T m = p.mass, r = p.radius;
  const T kept = select(p.group == kWideFrozen, T{}, T{} + 1.0);
  const T drag_mass = select(mobile, h.drag * m, T{});
  const T drag_inertia = select(mobile, h.drag * (kSphereInertiaFactor * m * r * r), T{});
  const T kick = h.integrate ? select(mobile, h.dtf * p.inv_mass, T{}) : T{};
  const T kick_rotate = h.integrate ? select(mobile, h.dtfrotate / (r * r * m), T{}) : T{};
  for (int c = 0; c < 3; ++c) {
    p.f[c] = kept * (p.f[c] + m * h.g[c] - drag_mass * p.v[c]) + 0.0;
    p.torque[c] = kept * (p.torque[c] - drag_inertia * p.omega[c]) + 0.0;
    p.v[c] = p.v[c] + kick * p.f[c];
    p.omega[c] = p.omega[c] + kick_rotate * p.torque[c];
  }
  const T v2 = p.v[0] * p.v[0] + p.v[1] * p.v[1] + p.v[2] * p.v[2];
  const T w2 = p.omega[0] * p.omega[0] + p.omega[1] * p.omega[1] + p.omega[2] * p.omega[2];
  return {select(mobile, 0.5 * m * (v2 + kSphereInertiaFactor * r * r * w2), T{}), select(mobile, v2, T{}),
          lanes_and(mobile, non_finite_lanes(p.x[0] + p.x[1] + p.x[2] + v2))};
}

// Runs body(lane, i) over the slots [first, last): with `four`, four slots at a time with a Lanes4
// lane (i the first of them) and the rest one at a time with a double; else all one at a time.
template <class Body>
[[gnu::always_inline]] inline void over_lanes(bool four, std::uint32_t first, std::uint32_t last, Body&& body) {
  std::uint32_t i = first;
  if (four)
    for (; i + 4 <= last; i += 4) body(Lanes4{}, i);
  for (; i < last; ++i) body(double{}, i);
}

inline double lane_max(double a, double b) { return std::max(a, b); }
inline Lanes4 lane_max(Lanes4 a, Lanes4 b) { return a < b ? b : a; }  // std::max's choice, lane by lane
inline double largest_lane(Lanes4 a) { return std::max(std::max(a[0], a[1]), std::max(a[2], a[3])); }
inline bool any_lane(Mask4 a) { return (a[0] | a[1] | a[2] | a[3]) != 0; }

// A block's health tallies in one lane type: the largest squared speed and displacement, any
// non-finite particle, any driven one.
template <class T>
struct LaneMaxima {
  T speed{}, displacement{};
  typename LaneTraits<T>::Mask non_finite{}, driven{};
};

// The tallies of a loop over_lanes: four-lane and one-lane parts, joined at the end. A largest value
// does not depend on the order in which the lanes are compared (NaN is never chosen).
struct BlockMaxima {
  LaneMaxima<Lanes4> wide;
  LaneMaxima<double> narrow;

  template <class T>
  LaneMaxima<T>& of() {
    if constexpr (std::is_same_v<T, Lanes4>) return wide;
    else return narrow;
  }
  double speed() const { return std::max(largest_lane(wide.speed), narrow.speed); }
  double displacement() const { return std::max(largest_lane(wide.displacement), narrow.displacement); }
  bool non_finite() const { return any_lane(wide.non_finite) || narrow.non_finite; }
  bool driven() const { return any_lane(wide.driven) || narrow.driven; }
};

}  // namespace sfrdem
