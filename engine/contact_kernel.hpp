#pragma once
// One frictional contact, step by step as docs/physics/dem.md §2.2-2.4 (and LAMMPS's granular pair
// styles) define it. Used for particle pairs and for walls (a wall is a partner of infinite radius
// and mass), so the two can never drift apart. Written in plain scalars: this is the hottest code of
// the engine, and explicit arithmetic keeps every value in a register.
#include "engine/contact_law.hpp"
#include "engine/vec3.hpp"

#include <cmath>
#include <type_traits>

namespace sfrdem {

struct ContactGeometry {
  Vec3 del;            // from the partner's contact reference to particle i: x_i - x_j, or x_i - wall point
  double rsq;          // |del|^2
  double r;            // |del|
  double overlap;      // R_i + R_j - r (pairs) or R_i - h (walls); positive in contact
  double hertz_radius; // R_i R_j / (R_i + R_j), R_i for a flat wall
};

struct ContactKinematics {
  Vec3 relative_velocity;  // v_i - v_j (or v_i - v_wall)
  Vec3 spin_sum;           // R_i omega_i + R_j omega_j (or R_i omega_i)
  double effective_mass;
};

struct ContactForce {
  Vec3 force;           // on particle i; the partner gets -force
  Vec3 torque_arm;      // (del x F_t)/r: particle i gets -R_i * torque_arm, the partner -R_j * torque_arm
  double normal_force;  // |F_n|, for diagnostics and statistics
};

// The contact on plain scalars, written without branches so that a loop over many contacts
// vectorises (see pair_batch.hpp); every lane does exactly the arithmetic of the scalar call, so the
// vectorised and scalar paths give the same bits. (s1, s2, s3) is the contact's tangential history s;
// with kUpdateHistory false (the set-up call at the start of a run) it is neither accumulated nor
// projected, exactly as in LAMMPS. Outputs: the force on particle i, the torque arm (del x F_t)/r
// (particle i gets -R_i times it, the partner -R_j times it) and |F_n|.
template <class Law, bool kUpdateHistory>
inline void contact_kernel(const ContactCoefficients& c, double dt, double dx, double dy, double dz, double r,
                           double overlap, double hertz_radius, double vr1, double vr2, double vr3, double w1,
                           double w2, double w3, double meff, double& s1, double& s2, double& s3, double& f1,
                           double& f2, double& f3, double& a1, double& a2, double& a3, double& fn_abs) {
  const double rinv = 1.0 / r;
  const double rsqinv = rinv * rinv;
  const double vnnr = vr1 * dx + vr2 * dy + vr3 * dz;
  const double vn_scale = vnnr * rsqinv;
  const double vt1 = vr1 - dx * vn_scale, vt2 = vr2 - dy * vn_scale, vt3 = vr3 - dz * vn_scale;
  const double wr1 = w1 * rinv, wr2 = w2 * rinv, wr3 = w3 * rinv;

  // Normal force: spring plus dashpot, both scaled by the law's factor (1 for Hooke).
  const double factor = Law::force_factor(overlap, hertz_radius);
  const double damp = meff * c.gamma_n * vnnr * rsqinv;
  const double ccel = (c.kn * overlap * rinv - damp) * factor;

  // Slip velocity at the contact point: v_t - (R_i w_i + R_j w_j) x n.
  const double vtr1 = vt1 + (dy * wr3 - dz * wr2);
  const double vtr2 = vt2 + (dz * wr1 - dx * wr3);
  const double vtr3 = vt3 + (dx * wr2 - dy * wr1);

  if (kUpdateHistory) {
    s1 += vtr1 * dt;
    s2 += vtr2 * dt;
    s3 += vtr3 * dt;
  }
  // LAMMPS tests |s| != 0 before the projection; |s|^2 != 0 is the same test without a square root.
  const bool had_history = s1 * s1 + s2 * s2 + s3 * s3 != 0.0;
  if (kUpdateHistory) {
    const double rsht = (s1 * dx + s2 * dy + s3 * dz) * rsqinv;
    s1 -= rsht * dx;
    s2 -= rsht * dy;
    s3 -= rsht * dz;
  }

  const double mgt = meff * c.gamma_t;
  double fs1 = -(c.kt * s1 + mgt * vtr1) * factor;
  double fs2 = -(c.kt * s2 + mgt * vtr2) * factor;
  double fs3 = -(c.kt * s3 + mgt * vtr3) * factor;

  // Coulomb limit on the full normal force (damping included, absolute value). Sliding rescales the
  // history to the cone: s <- ratio (s + o) - o with o = m gamma_t v_t / k_t (o = 0 without tangential
  // damping, when the formula is exactly s <- ratio s). Sliding without history: no tangential force.
  const double fs_squared = fs1 * fs1 + fs2 * fs2 + fs3 * fs3;
  fn_abs = std::fabs(ccel * r);
  const double fn = c.mu * fn_abs;
  // Everything is computed unconditionally and then selected, so that the loop has no branches;
  // the unselected values may be infinite or NaN (fs = 0, k_t = 0) and are never used.
  const bool sliding = fs_squared > fn * fn;
  const bool rescale = sliding & had_history;
  const double cone_ratio = fn / std::sqrt(fs_squared);
  const double sliding_ratio = had_history ? cone_ratio : 0.0;
  const double ratio = sliding ? sliding_ratio : 1.0;
  const bool damped = mgt != 0.0;
  const double q1 = mgt * vtr1 / c.kt, q2 = mgt * vtr2 / c.kt, q3 = mgt * vtr3 / c.kt;
  const double o1 = damped ? q1 : 0.0, o2 = damped ? q2 : 0.0, o3 = damped ? q3 : 0.0;
  const double r1 = ratio * (s1 + o1) - o1, r2 = ratio * (s2 + o2) - o2, r3 = ratio * (s3 + o3) - o3;
  s1 = rescale ? r1 : s1;
  s2 = rescale ? r2 : s2;
  s3 = rescale ? r3 : s3;
  fs1 *= ratio;
  fs2 *= ratio;
  fs3 *= ratio;

  f1 = dx * ccel + fs1;
  f2 = dy * ccel + fs2;
  f3 = dz * ccel + fs3;
  a1 = (dy * fs3 - dz * fs2) * rinv;
  a2 = (dz * fs1 - dx * fs3) * rinv;
  a3 = (dx * fs2 - dy * fs1) * rinv;
}

// The same contact on engine vectors, for walls and other single contacts.
template <class Law>
inline ContactForce evaluate_contact(const Law& law, const ContactGeometry& g, const ContactKinematics& k,
                                     Vec3& shear, bool update_history, double dt) {
  ContactForce out;
  double s1 = shear.x(), s2 = shear.y(), s3 = shear.z();
  double f1, f2, f3, a1, a2, a3;
  auto run = [&](auto update) {
    contact_kernel<Law, decltype(update)::value>(
        law.c, dt, g.del.x(), g.del.y(), g.del.z(), g.r, g.overlap, g.hertz_radius, k.relative_velocity.x(),
        k.relative_velocity.y(), k.relative_velocity.z(), k.spin_sum.x(), k.spin_sum.y(), k.spin_sum.z(),
        k.effective_mass, s1, s2, s3, f1, f2, f3, a1, a2, a3, out.normal_force);
  };
  if (update_history) run(std::true_type{});
  else run(std::false_type{});
  shear = Vec3(s1, s2, s3);
  out.force = Vec3(f1, f2, f3);
  out.torque_arm = Vec3(a1, a2, a3);
  return out;
}

}  // namespace sfrdem
