// Restart: a run stopped part-way (with a checkpoint) and resumed gives the same bits as a run that
// was never stopped: outputs, thermo and the final state.
#include "scene_fixtures.hpp"
#include "scene_runner.hpp"

#include "scenarios/run/interrupt.hpp"

#include <gtest/gtest.h>

namespace sfrdem::testing {
namespace {

std::string last_snapshot(const std::string& dir) {
  std::string last;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/snapshots"))
    last = std::max(last, "snapshots/" + e.path().filename().string());
  return last;
}

TEST(Restart, StoppedAndResumedCouetteIsBitIdentical) {
  const auto scene = tiny_couette();
  const auto whole = run_scene(scene, fresh_folder("restart-whole"));
  const double shear_start = whole.manifest["results"]["couette"]["shear_started_at"];
  const std::string split = fresh_folder("restart-split");
  // Stop in the middle of the shearing window, then resume (with two threads: results do not depend
  // on the thread count either).
  EXPECT_THROW(run_scene(scene, split, shear_start + 3.3), scenarios::Interrupted);
  EXPECT_TRUE(std::filesystem::exists(split + "/checkpoint.bin"));
  EXPECT_FALSE(std::filesystem::exists(split + "/profiles.csv"));
  run_scene(scene, split, INFINITY, /*resume=*/true, /*threads=*/2);
  // Profiles, thermo and every particle's final position (the last snapshot) agree to the bit. (The
  // checkpoints themselves differ: they also carry the wall-clock timings.)
  for (const std::string& file : std::vector<std::string>{"profiles.csv", "thermo.csv", last_snapshot(whole.dir)})
    EXPECT_TRUE(read_text(whole.dir + "/" + file) == read_text(split + "/" + file)) << file;
}

TEST(Restart, StoppedDuringThePackingResumesIdentically) {
  auto scene = tiny_silo();
  scene["drain"]["duration"] = 3;
  scene["measure"]["window_start"] = 1;
  scene["measure"]["window_end"] = 3;
  const auto whole = run_scene(scene, fresh_folder("restart-silo-whole"));
  const double settled = whole.manifest["results"]["packing"]["settled_at"];
  // Once while the fill still falls, once while the drag settles it: the settling test reads the last
  // step's kinetic energy, which a resumed run must have before its first step (a kill -9 test found
  // it missing: the resumed packing counted as settled at once).
  for (const double stop : {4.0, settled - 0.1}) {
    const std::string split = fresh_folder("restart-silo-split");
    EXPECT_THROW(run_scene(scene, split, stop), scenarios::Interrupted);
    run_scene(scene, split, INFINITY, true);
    for (const std::string& file :
         std::vector<std::string>{"profiles.csv", "width.csv", "flow_rate.csv", "thermo.csv", last_snapshot(whole.dir)})
      EXPECT_TRUE(read_text(whole.dir + "/" + file) == read_text(split + "/" + file)) << file << " (stopped at " << stop << ")";
  }
}

}  // namespace
}  // namespace sfrdem::testing
