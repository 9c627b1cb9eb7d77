// SceneRun's quiet steps: steps before a scene's next scheduled action run as one Simulation::run(),
// and must leave the scene acting at exactly the steps, and on exactly the bits, of stepping one by one.
#include "scene_runner.hpp"

#include "scenarios/run/scene_run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace sfrdem::testing {
namespace {

using scenarios::SceneRun;

// Spheres dropped in a row onto a floor: contacts, bounces and rebuilds within a few thousand steps.
Simulation falling_row() {
  SimulationSettings s;
  s.law = ContactLawKind::hooke;
  s.pair = {2e5, 2e5 * 2.0 / 7.0, 50.0, 0.0, 0.5};
  s.dt = 1e-4;
  Simulation sim(s);
  for (int k = 0; k < 20; ++k) {
    ParticleState p;
    p.id = static_cast<std::uint64_t>(k + 1);
    p.x = Vec3(1.05 * k, 0.0, 0.52 + 0.01 * k);
    p.v = Vec3(0.1, 0.0, -0.5);
    p.radius = 0.5;
    p.mass = 1.0;
    sim.particles().add(p);
  }
  Wall floor;
  floor.name = "floor";
  floor.shape = PlaneWall{};
  floor.coefficients = s.pair;
  sim.add_wall(floor);
  return sim;
}

TEST(SceneRun, StepsClearOfCountsTheStepsBeforeADueTime) {
  Simulation sim = falling_row();
  // Due once the clock reaches t_due - dt/2: at 10 dt from now it acts after the 10th step, so 9
  // steps pass first, and the 10th is the one after which the scene looks again.
  EXPECT_EQ(SceneRun::steps_clear_of(sim, 10e-4), 9u);
  EXPECT_EQ(SceneRun::steps_clear_of(sim, 0.0), 1u);     // due now
  EXPECT_EQ(SceneRun::steps_clear_of(sim, -1.0), 1u);    // overdue
  EXPECT_EQ(SceneRun::steps_clear_of(sim, NAN), 1u);
  EXPECT_GT(SceneRun::steps_clear_of(sim, INFINITY), 1000000000u);
}

TEST(SceneRun, QuietStepsActAtTheStepsAndBitsOfSingleSteps) {
  // A schedule that is no multiple of dt, so that its due steps fall at every rounding of the clock.
  constexpr double kEvery = 0.0137;
  struct Outcome {
    std::vector<std::uint64_t> acted_at;
    std::size_t looks = 0;
    Simulation sim;
  };
  auto run = [&](bool quiet) {
    Outcome o{{}, 0, falling_row()};
    double next = kEvery;
    SceneRun scene(o.sim, fresh_folder(quiet ? "scene-run-quiet" : "scene-run-single"), nlohmann::json::object(), 0.0,
                   [](std::ostream&) {});
    auto each_step = [&] {
      ++o.looks;
      if (o.sim.time() >= next - 0.5 * o.sim.dt()) {
        o.acted_at.push_back(o.sim.step_count());
        next += kEvery;
      }
    };
    if (quiet)
      scene.advance("fall", 0.3, each_step, {}, [&] { return SceneRun::steps_clear_of(o.sim, next); });
    else
      scene.advance("fall", 0.3, each_step);
    return o;
  };
  const Outcome single = run(false), quiet = run(true);
  ASSERT_EQ(single.sim.step_count(), 3000u);
  ASSERT_GT(single.sim.statistics().wall_contacts, 0u);
  EXPECT_EQ(quiet.sim.step_count(), single.sim.step_count());
  EXPECT_EQ(quiet.acted_at, single.acted_at);
  EXPECT_EQ(single.acted_at.size(), 21u);
  EXPECT_LT(quiet.looks, single.looks / 10);  // it did run in chunks
  const auto& a = single.sim.particles();
  const auto& b = quiet.sim.particles();
  EXPECT_EQ(0, std::memcmp(a.x.data(), b.x.data(), sizeof(Vec3) * a.x.size()));
  EXPECT_EQ(0, std::memcmp(a.v.data(), b.v.data(), sizeof(Vec3) * a.v.size()));
  EXPECT_EQ(0, std::memcmp(a.omega.data(), b.omega.data(), sizeof(Vec3) * a.omega.size()));
}

}  // namespace
}  // namespace sfrdem::testing
