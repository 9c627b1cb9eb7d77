// The Verlet lists hold every pair within reach exactly once, whichever block owns it, through
// periodic images and wedge rotations alike, against a brute-force search over all pairs and images.
#include "test_support.hpp"

#include "engine/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

namespace sfrdem::testing {
namespace {

using PairCounts = std::map<std::pair<std::uint64_t, std::uint64_t>, int>;

std::pair<std::uint64_t, std::uint64_t> unordered(std::uint64_t a, std::uint64_t b) { return {std::min(a, b), std::max(a, b)}; }

PairCounts listed_pairs(const Simulation& s) {
  const auto& list = s.neighbors();
  const auto& id = s.particles().id;
  PairCounts counts;
  for (std::size_t i = 0; i + 1 < list.offset.size(); ++i)
    for (std::uint32_t e = list.offset[i]; e < list.offset[i + 1]; ++e)
      ++counts[unordered(id[i], id[NeighborList::slot_of(list.partner[e])])];
  return counts;
}

// Every pair closer than R_i + R_j + skin through some image (at most one can be: the domain is at
// least twice the reach across), except pairs of two rigid particles.
PairCounts brute_force_pairs(const Simulation& s) {
  const auto& p = s.particles();
  const auto& transforms = s.boundaries().transforms();
  const double skin = s.settings().neighbor.skin;
  PairCounts counts;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      if (p.group[i] != Group::mobile && p.group[j] != Group::mobile) continue;
      const double cut = p.radius[i] + p.radius[j] + skin;
      for (const ImageTransform& t : transforms)
        if ((p.x[i] - t.apply(p.x[j])).squaredNorm() < cut * cut) {
          ++counts[unordered(p.id[i], p.id[j])];
          break;
        }
    }
  return counts;
}

Simulation random_scene(bool wedge, CpuPath path) {
  auto settings = hooke_settings();
  settings.cpu_path = path;  // the AVX-512 path scans candidates eight at a time, the others one
  settings.neighbor.min_particles_per_block = 50;  // many blocks, so that many pairs cross blocks
  Simulation s(settings);
  Random random(wedge ? 11 : 7);
  for (std::uint64_t id = 1; id <= 1500; ++id) {
    Vec3 x;
    if (wedge) {
      const double rho = random.uniform(10.0, 20.0), theta = random.uniform(0.0, M_PI / 3.0);
      x = Vec3(rho * std::cos(theta), rho * std::sin(theta), random.uniform(0.0, 6.0));
    } else {
      x = Vec3(random.uniform(0.0, 30.0), random.uniform(0.0, 8.0), random.uniform(0.0, 6.0));
    }
    auto q = sphere(id, x, Vec3::Zero(), random.uniform(0.7, 1.2));  // polydisperse
    if (id % 10 == 0) q.group = Group::frozen;
    s.particles().add(q);
  }
  if (wedge) s.boundaries().set_wedge(M_PI / 3.0, Vec3::Zero());
  else s.boundaries().set_periodic_box(Vec3::Zero(), Vec3(30.0, 8.0, 6.0), {true, true, false});
  return s;
}

TEST(NeighbourList, HoldsEveryPairWithinReachExactlyOnce) {
  for (const CpuPath path : available_cpu_paths())
    for (const bool wedge : {false, true}) {
      const std::string label = std::string(wedge ? "wedge" : "periodic box") + ", " + cpu_path_name(path);
      Simulation s = random_scene(wedge, path);
      s.initialise();
      ASSERT_GT(s.blocks().count, 4) << label;
      const PairCounts listed = listed_pairs(s), expected = brute_force_pairs(s);
      ASSERT_GT(expected.size(), 3000u);
      EXPECT_EQ(listed.size(), expected.size()) << label;
      for (const auto& [pair, count] : listed) {
        EXPECT_EQ(count, 1) << label << ": pair " << pair.first << "-" << pair.second << " listed " << count << " times";
        EXPECT_TRUE(expected.count(pair)) << label << ": pair " << pair.first << "-" << pair.second << " is out of reach";
      }
    }
}

}  // namespace
}  // namespace sfrdem::testing
