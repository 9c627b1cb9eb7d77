// Every scene writes the same cost block (scenarios/run/run_cost.hpp), so that campaigns, the
// throughput estimate and the benchmarks read one set of keys whatever the scene.
#include "scene_fixtures.hpp"
#include "scene_runner.hpp"

#include <gtest/gtest.h>

namespace sfrdem::testing {
namespace {

TEST(RunCost, TheBoxAndTheChapterScenesWriteOneCostBlock) {
  const nlohmann::json box = {
      {"scenario", "box"},
      {"box", {{"lo", {0, 0, 0}}, {"hi", {6, 6, 10}}, {"periodic", {true, true, false}}}},
      {"particles", {{"source", "lattice"}, {"lattice", {{"lo", {0, 0, 0}}, {"hi", {6, 6, 4}}, {"spacing", 1.0}}}}},
      {"walls", {{{"type", "plane"}, {"point", {0, 0, 0}}, {"normal", {0, 0, 1}}}}},
      {"run", {{"steps", 200}}}};
  const SceneOutcome boxed = run_scene(box, fresh_folder("cost-box"));
  const nlohmann::json& cost = boxed.manifest["results"]["cost"];
  const double particles = boxed.manifest["results"]["particles"].get<double>();
  EXPECT_GT(particles, 100);
  EXPECT_EQ(cost["steps"], 200);
  EXPECT_EQ(cost["particle_steps"].get<double>(), 200 * particles);  // nothing inserted or removed
  EXPECT_EQ(cost["threads"], scene_threads(1));

  const SceneOutcome drained = run_scene(with_one_frame_pair_window(tiny_silo(), 2), fresh_folder("cost-silo"));
  std::vector<std::string> box_keys, silo_keys;
  for (const auto& [key, value] : cost.items()) box_keys.push_back(key);
  for (const auto& [key, value] : drained.manifest["results"]["cost"].items()) silo_keys.push_back(key);
  EXPECT_EQ(box_keys, silo_keys);
}

}  // namespace
}  // namespace sfrdem::testing
