// `sfrdem remeasure`: a finished run measured again from its snapshots gives the very numbers it
// measured in situ, another window gives another measurement, and nothing but measure.* and sfr.*
// keys may change; bad requests (a run without snapshots, a folder a live run holds) are refused
// with exit 2 and nothing written.
#include "program_support.hpp"
#include "scene_fixtures.hpp"
#include "scene_runner.hpp"

#include "io/folder_lock.hpp"
#include "io/lammps_files.hpp"
#include "io/snapshot_file.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>

namespace sfrdem::testing {
namespace {

class Remeasure : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    couette_ = new std::string(run_scene(tiny_couette(), fresh_folder("remeasure-couette")).dir);
    silo_ = new std::string(run_scene(tiny_silo(), fresh_folder("remeasure-silo")).dir);
  }
  static void TearDownTestSuite() {
    delete couette_;
    delete silo_;
  }
  static std::string* couette_;
  static std::string* silo_;
};
std::string* Remeasure::couette_ = nullptr;
std::string* Remeasure::silo_ = nullptr;

TEST_F(Remeasure, TheSameSettingsGiveTheSameCouetteNumbers) {
  const std::string out = fresh_folder("remeasured-couette");
  const auto r = run_sfrdem({"remeasure", *couette_, "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto before = read_json(*couette_ + "/comparison.json"), after = read_json(out + "/comparison.json");
  EXPECT_EQ(after["comparison"]["half_width_dem"], before["comparison"]["half_width_dem"]);
  EXPECT_EQ(after["comparison"]["half_width_dem_uncertainty"], before["comparison"]["half_width_dem_uncertainty"]);
  EXPECT_EQ(read_text(out + "/profiles.csv"), read_text(*couette_ + "/profiles.csv"));
  EXPECT_EQ(read_text(out + "/half_width_history.csv"), read_text(*couette_ + "/half_width_history.csv"));
  EXPECT_EQ(read_json(out + "/manifest.json")["results"]["remeasured_from"], *couette_);
}

TEST_F(Remeasure, TheSameSettingsGiveTheSameSiloNumbers) {
  const std::string out = fresh_folder("remeasured-silo");
  const auto r = run_sfrdem({"remeasure", *silo_, "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto before = read_json(*silo_ + "/comparison.json")["dem"], after = read_json(out + "/comparison.json")["dem"];
  EXPECT_EQ(after["width2_slope"], before["width2_slope"]);
  EXPECT_EQ(after["width2_slope_uncertainty"], before["width2_slope_uncertainty"]);
  // The discharge comes back from the run's flow_rate.csv, whose numbers read back exactly.
  EXPECT_EQ(after["flow_rate"]["rate"], before["flow_rate"]["rate"]);
  EXPECT_EQ(after["flow_rate"]["uncertainty"], before["flow_rate"]["uncertainty"]);
  EXPECT_EQ(read_text(out + "/width.csv"), read_text(*silo_ + "/width.csv"));
}

TEST_F(Remeasure, AnotherWindowIsAnotherMeasurement) {
  const std::string out = fresh_folder("remeasured-window");
  const auto r = run_sfrdem({"remeasure", *couette_, "--out", out, "--set", "measure.window_start=5"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto after = read_json(out + "/comparison.json");
  EXPECT_EQ(after["inputs"]["measure"]["window_start"], 5);
  // Pairs of frames every 0.5 tau over 5..8 tau instead of 2..8 tau: half as many.
  const auto before = read_json(*couette_ + "/comparison.json");
  EXPECT_EQ(2 * after["dem"]["pairs_used"].get<int>(), before["dem"]["pairs_used"].get<int>());
  EXPECT_NE(after["comparison"]["half_width_dem"], before["comparison"]["half_width_dem"]);
}

TEST_F(Remeasure, RefusesWhatWouldChangeTheRunOrOverwriteIt) {
  const std::string out = fresh_folder("remeasured-refused");
  auto r = run_sfrdem({"remeasure", *couette_, "--out", out, "--set", "contact.mu=0.1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("contact.mu"), std::string::npos) << r.output;
  r = run_sfrdem({"remeasure", *couette_, "--out", out, "--set", "measure.window_start=-3"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("measure.window_start"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out)) << "nothing is written for a refused request";
  r = run_sfrdem({"remeasure", *couette_, "--out", *couette_});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = run_sfrdem({"remeasure", std::filesystem::temp_directory_path().string(), "--out", out});
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

TEST_F(Remeasure, RefusesARunWithoutSnapshotsAndNeverClearsALiveRunsFolder) {
  namespace fs = std::filesystem;
  // A run that kept no snapshots: refused by name, before any folder is made.
  const fs::path bare = fresh_folder("remeasure-no-snapshots");
  fs::copy(*silo_, bare, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  fs::remove_all(bare / "snapshots");
  const std::string out = fresh_folder("remeasured-nothing");
  auto r = run_sfrdem({"remeasure", bare.string(), "--out", out});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("measure.write_snapshots"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "nothing is written for a refused request";
  // A folder a live run holds (its lock taken here) is not cleared, even with --force.
  const fs::path live = fresh_folder("remeasure-live");
  fs::create_directories(live);
  std::ofstream(live / "manifest.json") << "{\"status\": \"running\"}";
  const io::FolderLock held(live.string());
  r = run_sfrdem({"remeasure", *silo_, "--out", live.string(), "--force"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(fs::exists(live / "manifest.json")) << "the live run's folder was cleared";
}

// Another engine's frames measured like for like: the run's own snapshots written out as LAMMPS text
// dumps (17 digits, so the positions are exact; times come back as timestep x dt, within rounding of
// the run's summed clock) and measured with `sfrdem measure` give the run's own numbers.
TEST_F(Remeasure, LammpsDumpsOfTheSameFramesGiveTheSameNumbers) {
  const std::string dumps = fresh_folder("lammps-dumps");
  std::filesystem::create_directories(dumps);
  for (const auto& entry : std::filesystem::directory_iterator(*couette_ + "/snapshots")) {
    const io::SnapshotFrame f = io::read_snapshot(entry.path().string());
    ParticleStore store;
    for (std::size_t k = 0; k < f.positions.size(); ++k) {
      ParticleState p;
      p.id = f.positions.id[k];
      p.x = f.positions.x[k];
      store.add(p);
    }
    std::ofstream out(dumps + "/dump." + std::to_string(f.positions.step) + ".txt");  // unpadded: order from the files
    io::write_lammps_dump(out, {static_cast<long long>(f.positions.step), Vec3(-20, -20, -1), Vec3(20, 20, 20), {false, false, false}},
                          store);
  }
  const std::string scene = write_json_file(fresh_folder("lammps-scene"), "scene.json", tiny_couette());
  const auto run = read_json(*couette_ + "/manifest.json");
  const std::string out = fresh_folder("lammps-measured");
  const auto r = run_sfrdem({"measure", scene, "--frames", dumps, "--out", out, "--start",
                             fmt::format("{:.17g}", run["results"]["couette"]["shear_started_at"].get<double>())});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto before = read_json(*couette_ + "/comparison.json")["comparison"], after = read_json(out + "/comparison.json")["comparison"];
  EXPECT_NEAR(after["half_width_dem"].get<double>(), before["half_width_dem"].get<double>(), 1e-9);
  EXPECT_NEAR(after["half_width_dem_uncertainty"].get<double>(), before["half_width_dem_uncertainty"].get<double>(), 1e-9);
  EXPECT_EQ(read_json(out + "/comparison.json")["dem"]["pairs_used"], read_json(*couette_ + "/comparison.json")["dem"]["pairs_used"]);
}

}  // namespace
}  // namespace sfrdem::testing
