// Binary collisions against the analytic damped oscillator and against LAMMPS 20220106 (docs/physics/dem.md §2.7-2.8).
// Discrete time shifts e_n by O(dt/t_c) from the analytic value: 0.883 becomes 0.886 in LAMMPS.
// Both engines run the same discrete algorithm, so we hold them to 1e-3 in e_n and one step in the
// contact duration (the phase of the first overlapping step depends on the initial gap).
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sfrdem::testing {
namespace {

Collision pair_collision(const SimulationSettings& settings, double v_rel) {
  Simulation s(settings);
  s.particles().add(sphere(1, Vec3(-0.5 - 0.01, 0, 0), Vec3(0.5 * v_rel, 0, 0)));
  s.particles().add(sphere(2, Vec3(0.5 + 0.01, 0, 0), Vec3(-0.5 * v_rel, 0, 0)));
  auto slot = [&](std::uint64_t id) { return slot_of_id(s, id); };
  return measure_collision(
      s, [&] { return 1.0 - (s.particles().x[slot(2)] - s.particles().x[slot(1)]).norm(); },
      [&] { return (s.particles().v[slot(2)] - s.particles().v[slot(1)]).x(); });
}

TEST(Collision, HookePairMatchesAnalyticAndLammps) {
  const auto settings = hooke_settings();
  const Collision c = pair_collision(settings, 2.0);
  // Analytic (docs/physics/dem.md §2.7): t_c = pi / sqrt(kn/meff - gamma^2/4), e_n = exp(-gamma t_c / 2).
  const auto scales = collision_scales(ContactLawKind::hooke, settings.pair, 0.5, 0.25, 2.0);
  EXPECT_NEAR(scales.collision_time / settings.dt, 49.7, 0.05);
  EXPECT_NEAR(scales.restitution, 0.883, 0.0005);
  EXPECT_NEAR(c.restitution, scales.restitution, 0.005 * scales.restitution);  // discrete-time shift < 0.5 %
  EXPECT_NEAR(c.restitution, 0.8863, 1e-3);
  EXPECT_NEAR(c.contact_steps, 49, 1);
}

TEST(Collision, HookeSphereOntoPlaneMatchesLammps) {
  const auto settings = hooke_settings();
  Simulation s(settings);
  s.particles().add(sphere(1, Vec3(0, 0, 0.51), Vec3(0, 0, -1.0)));
  s.add_wall(plane_wall(Vec3::Zero(), Vec3::UnitZ(), settings.pair));
  const Collision c = measure_collision(
      s, [&] { return 0.5 - s.particles().x[0].z(); }, [&] { return -s.particles().v[0].z(); });
  // m_eff = m against a wall: t_c = 70.4 steps, e_n = 0.839 analytic, 0.8398 in LAMMPS.
  EXPECT_NEAR(c.restitution, 0.8398, 1e-3);
  EXPECT_NEAR(c.contact_steps, 70, 1);
}

TEST(Collision, HookeSphereOntoOutsideOfCylinderMatchesPlane) {
  const auto settings = hooke_settings();
  Simulation s(settings);
  // Approach a radius-5 cylinder along its normal from outside; LAMMPS's zcylinder is two-sided.
  s.particles().add(sphere(1, Vec3(5.51, 0, 0), Vec3(-1.0, 0, 0)));
  Wall w;
  w.name = "cylinder";
  CylinderWall c;
  c.radius = 5.0;
  w.shape = c;
  w.coefficients = settings.pair;
  s.add_wall(w);
  const Collision col = measure_collision(
      s, [&] { return 0.5 - (s.particles().x[0].x() - 5.0); }, [&] { return -s.particles().v[0].x(); });
  EXPECT_NEAR(col.restitution, 0.8398, 1e-3);
  EXPECT_NEAR(col.contact_steps, 70, 1);
}

TEST(Collision, HertzPairMatchesLammpsAtThreeSpeeds) {
  const auto settings = hertz_settings();
  struct Case {
    double v, e_n;
    int steps;
  };
  // docs/physics/dem.md §2.8 test 4: gran/hertz/history 400000 NULL 100 NULL 0.5 0.
  for (const Case k : {Case{1.0, 0.9753, 185}, Case{0.1, 0.9843, 294}, Case{0.01, 0.9901, 464}}) {
    const Collision c = pair_collision(settings, k.v);
    EXPECT_NEAR(c.restitution, k.e_n, 1e-3) << "v_rel = " << k.v;
    EXPECT_NEAR(c.contact_steps, k.steps, 2) << "v_rel = " << k.v;
    // Undamped Hertz duration (docs/physics/dem.md §2.5) is an upper bound that damping shortens by a few per cent.
    const auto scales = collision_scales(ContactLawKind::hertz, settings.pair, 0.5, 0.25, k.v);
    EXPECT_NEAR(c.contact_steps * settings.dt, scales.collision_time, 0.05 * scales.collision_time);
  }
}

TEST(Collision, HertzSpeedDependenceFollowsSilbertScaling) {
  // e_n depends on the impact speed only through gamma_n (m/kn)^(3/5) v^(1/5) (docs/physics/dem.md §2.5): softening
  // kn by s with gamma_n -> gamma_n s^(-3/5) keeps e_n at every speed.
  const auto base = hertz_settings();
  auto soft = base;
  const double s = 10.0;
  soft.pair.kn /= s;
  soft.pair.kt /= s;
  soft.pair.gamma_n *= std::pow(s, -0.6);
  soft.dt *= std::pow(s, 0.4);
  for (double v : {1.0, 0.1}) {
    const Collision a = pair_collision(base, v), b = pair_collision(soft, v);
    EXPECT_NEAR(a.restitution, b.restitution, 2e-3) << "v_rel = " << v;
  }
}

}  // namespace
}  // namespace sfrdem::testing
