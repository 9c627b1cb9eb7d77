// The health check stops a run that has gone wrong, with a diagnosis, before non-finite numbers exist.
#include "test_support.hpp"

#include "engine/random.hpp"
#include "engine/time_step_rule.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sfrdem::testing {
namespace {

Simulation settling_column(SimulationSettings settings) {
  settings.gravity = Vec3(0, 0, -1);
  Simulation s(settings);
  Random random(5);
  std::uint64_t id = 1;
  for (int k = 0; k < 10; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 5; ++i)
        s.particles().add(sphere(id++, Vec3(0.5 + 1.01 * i, 0.5 + 1.01 * j, 0.5 + 1.01 * k),
                                 Vec3(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1))));
  s.boundaries().set_periodic_box(Vec3::Zero(), Vec3(5.05, 5.05, 20.0), {true, true, false});
  s.add_wall(plane_wall(Vec3::Zero(), Vec3::UnitZ(), settings.pair, "floor"));
  return s;
}

void expect_stopped_with_diagnosis(SimulationSettings settings) {
  // dt five times the critical step 2/omega_0 of one contact.
  const double critical = collision_scales(settings.law, settings.pair, 0.5, 0.25, 1.0).critical_step;
  settings.dt = 5.0 * critical;
  Simulation s = settling_column(settings);
  try {
    s.run(100000);
    FAIL() << "the run was not stopped";
  } catch (const PhysicsFailure& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("largest overlap"), std::string::npos) << what;
    EXPECT_NE(what.find("t_c"), std::string::npos) << what;
    EXPECT_NE(what.find("critical step"), std::string::npos) << what;
    EXPECT_NE(what.find("reduce dt"), std::string::npos) << what;
    for (const Vec3& x : s.particles().x) ASSERT_TRUE(x.allFinite());
    for (const Vec3& v : s.particles().v) ASSERT_TRUE(v.allFinite());
  }
}

SimulationSettings with_integrator(SimulationSettings s, Integrator integrator) {
  s.integrator = integrator;
  return s;
}

// One failing dt per method (integrator and law): the health check stops each with its diagnosis.
TEST(Health, FiveTimesTheCriticalStepIsStoppedHookeVerlet) { expect_stopped_with_diagnosis(hooke_settings()); }
TEST(Health, FiveTimesTheCriticalStepIsStoppedHertzVerlet) { expect_stopped_with_diagnosis(hertz_settings()); }
TEST(Health, FiveTimesTheCriticalStepIsStoppedHookeSymplecticEuler) {
  expect_stopped_with_diagnosis(with_integrator(hooke_settings(), Integrator::symplectic_euler));
}
TEST(Health, FiveTimesTheCriticalStepIsStoppedHertzSymplecticEuler) {
  expect_stopped_with_diagnosis(with_integrator(hertz_settings(), Integrator::symplectic_euler));
}

TEST(TimeStepRule, WarnsOutsideTheAccurateRangeAndRefusesBeyondTheFailureLine) {
  for (const auto& settings : {hooke_settings(), hertz_settings()}) {
    const double tc = collision_scales(settings.law, settings.pair, 0.5, 0.25, 1.0).collision_time;
    auto verdict = [&](double fraction) {
      const TimeStepContext c{fraction * tc, settings.law, collision_scales(settings.law, settings.pair, 0.5, 0.25, 1.0), 1.0};
      return assess_time_step(c);
    };
    EXPECT_EQ(verdict(0.02).verdict, TimeStepVerdict::safe);  // Silbert's t_c/dt = 50
    EXPECT_EQ(verdict(0.2).verdict, TimeStepVerdict::inaccurate);
    const auto unstable = verdict(0.5);
    EXPECT_EQ(unstable.verdict, TimeStepVerdict::unstable);
    EXPECT_NE(unstable.message.find("failure line"), std::string::npos) << unstable.message;
  }
}

TEST(Health, SafeStepRunsClean) {
  Simulation s = settling_column(hooke_settings());
  EXPECT_NO_THROW(s.run(20000));
  EXPECT_LT(s.last_health().max_overlap_fraction, 0.05);
}

}  // namespace
}  // namespace sfrdem::testing
