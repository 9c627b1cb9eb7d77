#pragma once
// The per-particle halves of a velocity Verlet step (LAMMPS fix nve/sphere), for the vectorised
// loops over a block: the second half of one step and the first half of the next may run in one loop
// (Simulation::run), and must then give exactly the bits of two separate loops, so both use these.
// Forced inline: called out of line, they keep the loop around them scalar.
#include "engine/particle_store.hpp"

#include <cmath>
#include <cstdint>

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

// A particle's group widened to the width of a double, so that the vectorised loops compare it in
// lanes as wide as the values it selects (GCC does not vectorise byte-wide masks over doubles).
inline std::int64_t wide_group(const MotionArrays& a, std::uint32_t i) { return static_cast<std::int64_t>(a.group[i]); }
constexpr std::int64_t kWideMobile = static_cast<std::int64_t>(Group::mobile);
constexpr std::int64_t kWideFrozen = static_cast<std::int64_t>(Group::frozen);
constexpr std::int64_t kWideDriven = static_cast<std::int64_t>(Group::driven);

struct FirstHalf {
  double dt;
  double dtf;        // the half kick's dt / 2
  double dtfrotate;  // dtf / (2/5)
  bool verlet;       // false: symplectic Euler, which drifts without a kick
};

// The first half of a step for slot i: a mobile particle is kicked (velocity Verlet only) and moved,
// frozen ones keep their velocity (their contacts see it) but never move; forces are cleared for the
// next sum. Returns the squared displacement since the last rebuild, 0 for driven particles (placed
// afterwards).
//
// The kernels select coefficients, not results (a particle that is not kicked gets v + 0 f), and
// write every component out: a select of a result, or a loop over the three components, makes GCC
// load conditionally, which it cannot vectorise over interleaved x, y, z. A selected coefficient
// rounds the update exactly as the unconditional one, and v + 0 f is v (for finite f; a NaN is
// reported by the health check anyway, and -0 may become +0).
[[gnu::always_inline]] inline double begin_step(const MotionArrays& a, std::uint32_t i, const FirstHalf& h) {
  const std::size_t k = 3 * static_cast<std::size_t>(i);
  const std::int64_t group = wide_group(a, i);
  const bool moves = group == kWideMobile;
  const double kick = moves & h.verlet ? h.dtf * a.inv_mass[i] : 0.0;
  const double kick_rotate = moves & h.verlet ? h.dtfrotate / (a.radius[i] * a.radius[i] * a.mass[i]) : 0.0;
  const double drift = moves ? h.dt : 0.0;
  const double v0 = a.v[k] + kick * a.f[k];
  const double v1 = a.v[k + 1] + kick * a.f[k + 1];
  const double v2 = a.v[k + 2] + kick * a.f[k + 2];
  a.v[k] = v0;
  a.v[k + 1] = v1;
  a.v[k + 2] = v2;
  a.omega[k] += kick_rotate * a.torque[k];
  a.omega[k + 1] += kick_rotate * a.torque[k + 1];
  a.omega[k + 2] += kick_rotate * a.torque[k + 2];
  const double x0 = a.x[k] + drift * v0, x1 = a.x[k + 1] + drift * v1, x2 = a.x[k + 2] + drift * v2;
  a.x[k] = x0;
  a.x[k + 1] = x1;
  a.x[k + 2] = x2;
  a.f[k] = a.f[k + 1] = a.f[k + 2] = 0.0;
  a.torque[k] = a.torque[k + 1] = a.torque[k + 2] = 0.0;
  const double d0 = x0 - a.x_built[k], d1 = x1 - a.x_built[k + 1], d2 = x2 - a.x_built[k + 2];
  const double squared = ((0.0 + d0 * d0) + d1 * d1) + d2 * d2;  // in the order of a loop over them
  return group == kWideDriven ? 0.0 : squared;
}

struct SecondHalf {
  double g[3];       // gravity
  double dtf;        // dt / 2 (velocity Verlet) or dt (symplectic Euler)
  double dtfrotate;  // dtf / (2/5)
  double drag;       // viscous drag rate on mobile particles
  bool integrate;    // false for the set-up force call: forces only
};

// What the health check tallies per particle after the kick.
struct ParticleTally {
  double kinetic_energy;  // mobile particles only
  double speed_squared;   // mobile particles only
  std::int64_t non_finite;  // 1: NaN or infinity in position or velocity (it spreads into the speed)
};

// The second half of a step for slot i: gravity on all but frozen particles (whose forces are
// dropped), drag and the kick on mobile ones. Coefficients selected, as in begin_step; a frozen
// particle's force is 0 times the sum, plus 0 so that it reads +0 in dumps, never -0.
[[gnu::always_inline]] inline ParticleTally end_step(const MotionArrays& a, std::uint32_t i, const SecondHalf& h) {
  const std::size_t k = 3 * static_cast<std::size_t>(i);
  const std::int64_t group = wide_group(a, i);
  const bool mobile = group == kWideMobile;
  const double m = a.mass[i], r = a.radius[i];
  const double kept = group == kWideFrozen ? 0.0 : 1.0;
  const double drag_mass = mobile ? h.drag * m : 0.0;
  const double drag_inertia = mobile ? h.drag * (kSphereInertiaFactor * m * r * r) : 0.0;
  const double kick = mobile & h.integrate ? h.dtf * a.inv_mass[i] : 0.0;
  const double kick_rotate = mobile & h.integrate ? h.dtfrotate / (r * r * m) : 0.0;
  const double f0 = kept * (a.f[k] + m * h.g[0] - drag_mass * a.v[k]) + 0.0;
  const double f1 = kept * (a.f[k + 1] + m * h.g[1] - drag_mass * a.v[k + 1]) + 0.0;
  const double f2 = kept * (a.f[k + 2] + m * h.g[2] - drag_mass * a.v[k + 2]) + 0.0;
  const double t0 = kept * (a.torque[k] - drag_inertia * a.omega[k]) + 0.0;
  const double t1 = kept * (a.torque[k + 1] - drag_inertia * a.omega[k + 1]) + 0.0;
  const double t2 = kept * (a.torque[k + 2] - drag_inertia * a.omega[k + 2]) + 0.0;
  const double v[3] = {a.v[k] + kick * f0, a.v[k + 1] + kick * f1, a.v[k + 2] + kick * f2};
  const double w[3] = {a.omega[k] + kick_rotate * t0, a.omega[k + 1] + kick_rotate * t1,
                       a.omega[k + 2] + kick_rotate * t2};
  a.f[k] = f0;
  a.f[k + 1] = f1;
  a.f[k + 2] = f2;
  a.torque[k] = t0;
  a.torque[k + 1] = t1;
  a.torque[k + 2] = t2;
  a.v[k] = v[0];
  a.v[k + 1] = v[1];
  a.v[k + 2] = v[2];
  a.omega[k] = w[0];
  a.omega[k + 1] = w[1];
  a.omega[k + 2] = w[2];
  const double v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  const double w2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  return {mobile ? 0.5 * m * (v2 + kSphereInertiaFactor * r * r * w2) : 0.0, mobile ? v2 : 0.0,
          mobile & !std::isfinite(a.x[k] + a.x[k + 1] + a.x[k + 2] + v2)};
}

}  // namespace sfrdem
