// Energy and momentum balance, periodic wrapping.
#include "test_support.hpp"

#include "engine/random.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sfrdem::testing {
namespace {

// A dilute gas of spheres in a periodic box, moving at random.
Simulation random_gas(SimulationSettings settings, int per_side, double spacing, double speed, std::uint64_t seed) {
  Simulation s(std::move(settings));
  Random random(seed);
  std::uint64_t id = 1;
  for (int i = 0; i < per_side; ++i)
    for (int j = 0; j < per_side; ++j)
      for (int k = 0; k < per_side; ++k) {
        Vec3 x(spacing * (i + 0.5), spacing * (j + 0.5), spacing * (k + 0.5));
        Vec3 v(random.uniform(-speed, speed), random.uniform(-speed, speed), random.uniform(-speed, speed));
        auto p = sphere(id++, x, v);
        p.omega = Vec3(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
        s.particles().add(p);
      }
  const double L = spacing * per_side;
  s.boundaries().set_periodic_box(Vec3::Zero(), Vec3::Constant(L), {true, true, true});
  return s;
}

TEST(Conservation, MomentumIsConservedInAPeriodicBox) {
  // Every pair force is applied once with both signs; only the summation rounding remains.
  auto settings = hooke_settings();
  Simulation s = random_gas(settings, 8, 1.2, 1.0, 7);
  auto momentum = [&] {
    Vec3 p = Vec3::Zero();
    for (std::size_t i = 0; i < s.particles().size(); ++i) p += s.particles().mass[i] * s.particles().v[i];
    return p;
  };
  double scale = 0.0;
  for (std::size_t i = 0; i < s.particles().size(); ++i) scale += s.particles().v[i].norm();
  s.initialise();
  const Vec3 before = momentum();
  const double ke_before = s.kinetic_energy();
  s.run(3000);
  EXPECT_LT(s.kinetic_energy(), 0.99 * ke_before);  // collisions did happen (damping took energy)
  EXPECT_LT((momentum() - before).norm(), 1e-12 * scale);
}

TEST(Conservation, EnergyIsConservedWithoutDamping) {
  // Frictionless, undamped Hertz contacts: velocity Verlet keeps the total energy within
  // O((omega dt)^2) of its start. At v ~ 1 the contact frequency is omega0 ~ 340/tau, so
  // (omega0 dt)^2 ~ 1.2e-3 of the energy in a contact, a small part of the total.
  auto settings = hertz_settings();
  settings.pair.gamma_n = 0.0;
  settings.pair.mu = 0.0;
  Simulation s = random_gas(settings, 8, 1.2, 1.0, 11);
  s.initialise();
  const double e0 = s.kinetic_energy() + s.elastic_energy();
  double worst = 0.0;
  for (int k = 0; k < 20; ++k) {
    s.run(500);
    const double e = s.kinetic_energy() + s.elastic_energy();
    worst = std::max(worst, std::fabs(e - e0) / e0);
  }
  EXPECT_LT(worst, 1e-4);
  // With damping the same gas must lose energy: the check above can fail.
  settings.pair.gamma_n = 50.0;
  Simulation damped = random_gas(settings, 8, 1.2, 1.0, 11);
  damped.initialise();
  const double d0 = damped.kinetic_energy();
  damped.run(10000);
  EXPECT_LT(damped.kinetic_energy(), 0.98 * d0);  // e_n ~ 0.98 per collision: a few per cent per tau
}

TEST(Conservation, ParticleCrossesPeriodicFaceAndCollidesAcrossIt) {
  // Two spheres meeting across the x face collide exactly like two inside the box.
  auto settings = hooke_settings();
  Simulation s(settings);
  // Sphere 1 crosses x = 0 at t = 0.3 and meets sphere 2 across the face at t = 0.5.
  s.particles().add(sphere(1, Vec3(0.3, 5, 5), Vec3(-1, 0, 0)));
  s.particles().add(sphere(2, Vec3(8.3, 5, 5), Vec3(1, 0, 0)));
  s.boundaries().set_periodic_box(Vec3::Zero(), Vec3::Constant(10), {true, true, true});
  s.initialise();
  s.run(6000);
  const auto& p = s.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GE(p.x[i].x(), -0.05);
    EXPECT_LT(p.x[i].x(), 10.05);
  }
  const double v1 = p.v[slot_of_id(s, 1)].x(), v2 = p.v[slot_of_id(s, 2)].x();
  EXPECT_NEAR(v1 - v2, 2.0 * 0.8863, 2e-3);  // they separate at e_n times the approach speed
  EXPECT_GT(v1, 0.0);
  EXPECT_GT(p.x[slot_of_id(s, 1)].x(), 9.0);  // sphere 1 was wrapped to the far side
}

}  // namespace
}  // namespace sfrdem::testing
