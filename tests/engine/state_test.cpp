// The engine's binary state: a simulation restored from it continues bit for bit.
#include "test_support.hpp"

#include "engine/random.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <sstream>

namespace sfrdem::testing {
namespace {

// A sheared wedge of an annulus under gravity: remaps across the faces, image pairs, frozen and
// driven particles, a wall: everything the state has to carry.
Simulation sheared_wedge() {
  auto settings = hertz_settings();
  settings.gravity = Vec3(0, 0, -1);
  Simulation s(settings);
  Random random(9);
  std::uint64_t id = 1;
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 12; ++j) {
        const double r = 10.5 + 1.02 * i, theta = (j + 0.5) * (M_PI / 3.0) / 12.0;
        auto p = sphere(id++, Vec3(r * std::cos(theta), r * std::sin(theta), 0.5 + 1.02 * k + random.uniform(0, 0.01)));
        s.particles().add(p);
      }
  s.boundaries().set_wedge(M_PI / 3.0, Vec3::Zero());
  s.add_wall(plane_wall(Vec3::Zero(), Vec3::UnitZ(), settings.pair, "floor"));
  s.initialise();
  for (std::size_t i = 0; i < s.particles().size(); ++i) {
    const double r = std::hypot(s.particles().x[i].x(), s.particles().x[i].y());
    if (r < 11.5) s.set_group(i, Group::driven);
    if (r > 17.0) s.set_group(i, Group::frozen);
  }
  s.driven_motion() = DrivenMotion{Vec3::Zero(), Vec3::UnitZ(), 0.5, Vec3::Zero()};
  return s;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(T) * a.size()) == 0;
}

TEST(State, RestoredSimulationContinuesBitForBit) {
  Simulation whole = sheared_wedge();
  whole.run(4000);

  Simulation first = sheared_wedge();
  first.run(2000);
  std::stringstream state;
  first.save_state(state);
  Simulation second = sheared_wedge();  // walls and boundaries rebuilt from the same input
  second.load_state(state);
  second.run(2000);

  ASSERT_GT(whole.statistics().rebuilds, 3u);
  EXPECT_EQ(whole.step_count(), second.step_count());
  EXPECT_TRUE(same_bits(whole.particles().id, second.particles().id));
  EXPECT_TRUE(same_bits(whole.particles().x, second.particles().x));
  EXPECT_TRUE(same_bits(whole.particles().v, second.particles().v));
  EXPECT_TRUE(same_bits(whole.particles().omega, second.particles().omega));
  EXPECT_TRUE(same_bits(whole.neighbors().shear, second.neighbors().shear));
}

TEST(State, RefusesAStateWrittenForOtherWalls) {
  Simulation a = sheared_wedge();
  a.run(10);
  std::stringstream state;
  a.save_state(state);
  Simulation other(hertz_settings());  // no walls
  EXPECT_THROW(other.load_state(state), std::runtime_error);
  std::stringstream garbage("not a state");
  EXPECT_THROW(other.load_state(garbage), std::runtime_error);
}

}  // namespace
}  // namespace sfrdem::testing
