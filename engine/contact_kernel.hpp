#pragma once
// One frictional contact, step by step as physics/dem.md §2.2-2.4 (and LAMMPS's granular pair
// styles) define it. Used for particle pairs and for walls (a wall is a partner of infinite radius
// and mass), so the two can never drift apart.
#include "engine/vec3.hpp"

#include <cmath>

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
  Vec3 force;         // on particle i; the partner gets -force
  Vec3 torque_arm;    // (del x F_t)/r: particle i gets -R_i * torque_arm, the partner -R_j * torque_arm
  double normal_force;  // |F_n|, for diagnostics and statistics
};

// `shear` is the contact's tangential history s. With update_history false (the set-up call at the
// start of a run) the history is neither accumulated nor projected, exactly as in LAMMPS.
template <class Law>
inline ContactForce evaluate_contact(const Law& law, const ContactGeometry& g, const ContactKinematics& k,
                                     Vec3& shear, bool update_history, double dt) {
  const auto& c = law.c;
  const double r = g.r;
  const double rinv = 1.0 / r;
  const double rsqinv = 1.0 / g.rsq;

  const double vnnr = k.relative_velocity.dot(g.del);
  const Vec3 vt = k.relative_velocity - g.del * (vnnr * rsqinv);
  const Vec3 wr = k.spin_sum * rinv;

  // Normal force: spring plus dashpot, both scaled by the law's factor (1 for Hooke).
  const double factor = Law::force_factor(g.overlap, g.hertz_radius);
  const double damp = k.effective_mass * c.gamma_n * vnnr * rsqinv;
  const double ccel = (c.kn * g.overlap * rinv - damp) * factor;

  // Slip velocity at the contact point: v_t - (R_i w_i + R_j w_j) x n.
  const Vec3 vtr = vt + g.del.cross(wr);

  if (update_history) shear += vtr * dt;
  const double shrmag = shear.norm();
  if (update_history) shear -= g.del * (shear.dot(g.del) * rsqinv);

  const Vec3 damping_velocity = vtr * (k.effective_mass * c.gamma_t);
  Vec3 fs = -(shear * c.kt + damping_velocity) * factor;

  // Coulomb limit on the full normal force (damping included, absolute value).
  const double fs_mag = fs.norm();
  const double fn = c.mu * std::fabs(ccel * r);
  if (fs_mag > fn) {
    if (shrmag != 0.0) {
      const double ratio = fn / fs_mag;
      if (c.gamma_t != 0.0) {
        const Vec3 offset = damping_velocity / c.kt;
        shear = ratio * (shear + offset) - offset;
      } else {
        shear *= ratio;
      }
      fs *= ratio;
    } else {
      fs.setZero();
    }
  }

  return {g.del * ccel + fs, g.del.cross(fs) * rinv, std::fabs(ccel * r)};
}

}  // namespace sfrdem
