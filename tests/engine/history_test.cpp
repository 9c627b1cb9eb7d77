// Tangential histories survive neighbour rebuilds, re-sorting and the change of which particle owns
// a pair.
#include "test_support.hpp"

#include "engine/random.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sfrdem::testing {
namespace {

// A sphere sliding and rolling over a bumpy bed of frozen spheres, under tilted gravity: it crosses
// many cells, so re-sorting moves it past the bed particles and flips pair ownership, while its
// contacts keep loaded tangential springs.
Simulation bumpy_slope(double skin) {
  auto settings = hooke_settings();
  settings.gravity = Vec3(0.7, 0.0, -1.0);  // 35 degrees: steeper than the 28 degree dips
  settings.neighbor.skin = skin;
  Simulation s(settings);
  std::uint64_t id = 1;
  for (int i = 0; i < 60; ++i) {
    auto p = sphere(id++, Vec3(0.95 * i, 0.0, 0.0));
    p.group = Group::frozen;
    s.particles().add(p);
  }
  s.particles().add(sphere(1000, Vec3(2.0, 0.0, 1.0)));
  return s;
}

TEST(History, SurvivesRebuildsReorderingAndOwnershipChanges) {
  // Same physics, very different rebuild schedules: skin 0.02 rebuilds ~50x more often than skin 0.5.
  Simulation often = bumpy_slope(0.02), rarely = bumpy_slope(0.5);
  for (int k = 0; k < 30; ++k) {
    often.run(1000);
    rarely.run(1000);
    often.request_rebuild();  // extra rebuilds, each one re-sorting
  }
  ASSERT_GT(often.statistics().rebuilds, 20 * rarely.statistics().rebuilds);
  const Vec3 xa = often.particles().x[slot_of_id(often, 1000)];
  const Vec3 xb = rarely.particles().x[slot_of_id(rarely, 1000)];
  EXPECT_GT(xa.x(), 3.3);  // it travelled over several bumps and cells
  // Only summation order differs; losing or mis-signing a history would move it by ~1e-2 d.
  EXPECT_LT((xa - xb).norm(), 1e-9);

  // Control: the same run without tangential springs ends elsewhere, so the comparison can fail.
  Simulation slippery = bumpy_slope(0.5);
  slippery.set_pair_friction(0.0);
  slippery.run(30000);
  EXPECT_GT((slippery.particles().x[slot_of_id(slippery, 1000)] - xb).norm(), 1e-3);
}

}  // namespace
}  // namespace sfrdem::testing
