#pragma once
// Small scenes shared by the engine tests. Coefficients are those of docs/physics/dem.md §2.8, where LAMMPS
// 20220106 measured the reference values.
#include "engine/simulation.hpp"

#include <memory>

namespace sfrdem::testing {

// pair_style gran/hooke/history 200000 NULL 50 NULL 0.5 0, dt = 1e-4, no gravity.
inline SimulationSettings hooke_settings() {
  SimulationSettings s;
  s.law = ContactLawKind::hooke;
  s.pair = {2e5, 2e5 * 2.0 / 7.0, 50.0, 0.0, 0.5};
  s.dt = 1e-4;
  s.gravity = Vec3::Zero();
  return s;
}

// pair_style gran/hertz/history 400000 NULL 100 NULL 0.5 0 (Silbert's 2e5 and 50, doubled).
inline SimulationSettings hertz_settings() {
  SimulationSettings s = hooke_settings();
  s.law = ContactLawKind::hertz;
  s.pair = hertz_from_silbert({2e5, 2e5 * 2.0 / 7.0, 50.0, 0.0, 0.5}, kPairReferenceHertzRadius);
  return s;
}

inline ParticleState sphere(std::uint64_t id, Vec3 x, Vec3 v = Vec3::Zero(), double diameter = 1.0) {
  ParticleState p;
  p.id = id;
  p.x = x;
  p.v = v;
  p.radius = 0.5 * diameter;
  p.mass = diameter * diameter * diameter;  // density 6/pi
  return p;
}

inline Wall plane_wall(const Vec3& point, const Vec3& normal, const ContactCoefficients& c, const std::string& name = "plane") {
  Wall w;
  w.name = name;
  PlaneWall p;
  p.point = point;
  p.normal = normal.normalized();
  w.shape = p;
  w.coefficients = c;
  return w;
}

inline std::size_t slot_of_id(const Simulation& s, std::uint64_t id) {
  const auto& ids = s.particles().id;
  for (std::size_t k = 0; k < ids.size(); ++k)
    if (ids[k] == id) return k;
  return ids.size();
}

struct Collision {
  double restitution;
  int contact_steps;
};

// Runs until the contact described by `overlap` has ended and reports e_n and the number of steps
// that ended with a nonzero overlap. `normal_speed` gives the approach (then separation) speed.
template <class Overlap, class NormalSpeed>
Collision measure_collision(Simulation& s, Overlap overlap, NormalSpeed normal_speed, int max_steps = 200000) {
  s.initialise();
  const double approach = normal_speed();
  int contact_steps = 0;
  bool touched = false;
  for (int k = 0; k < max_steps; ++k) {
    s.step();
    if (overlap() > 0.0) {
      ++contact_steps;
      touched = true;
    } else if (touched) {
      break;
    }
  }
  return {-normal_speed() / approach, contact_steps};
}

}  // namespace sfrdem::testing
