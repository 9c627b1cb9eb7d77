// The JSON files that ship with sfrdem are valid as they stand: every example scene loads, every
// campaign expands (each case checked by its scene), every speed-accuracy study reads with its full
// grid, and the fast presets keep to the step the study chose (dt = 0.05 t_c, docs/speed-accuracy.md).
#include "workflow/campaign/campaign_expansion.hpp"
#include "scenarios/scenario.hpp"
#include "scenarios/scene_builder.hpp"
#include "workflow/studies/speed_accuracy_spec.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace sfrdem::testing {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> json_files(const std::string& folder) {
  std::vector<std::string> out;
  for (const auto& entry : fs::directory_iterator(fs::path(SFRDEM_SOURCE_DIR) / folder))
    if (entry.path().extension() == ".json") out.push_back(entry.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ShippedFiles, ExampleScenesLoad) {
  const auto files = json_files("examples");
  ASSERT_GE(files.size(), 3u);
  for (const auto& f : files) EXPECT_NO_THROW(scenarios::load_scene_file(f)) << f;
}

TEST(ShippedFiles, CampaignsExpand) {
  const auto files = json_files("campaigns");
  // The chapter's four studies, each thesis-faithful and fast, beside the faithful references.
  for (const char* study : {"friction-sweep", "inner-radius", "shear-rate", "silo"})
    for (const std::string form : {"", "-fast"})
      EXPECT_TRUE(fs::exists(fs::path(SFRDEM_SOURCE_DIR) / "campaigns" / (study + form + ".json"))) << study << form;
  ASSERT_GE(files.size(), 8u);
  for (const auto& f : files) {
    try {
      const auto c = workflow::campaign::expand_campaign(workflow::campaign::read_campaign_file(f));
      EXPECT_FALSE(c.cases.empty()) << f;
      // Every case as its scene sees it, packings shared (a case reading a shared packing is checked too).
      for (const auto& k : c.cases) c.type->make(io::Config(k.scene, f + ", case " + k.id));
    } catch (const std::exception& e) {
      ADD_FAILURE() << f << ": " << e.what();
    }
  }
}

TEST(ShippedFiles, StudiesReadWithTheirFullGrid) {
  for (const auto& f : json_files("studies")) {
    try {
      const auto reduced = workflow::read_speed_accuracy_file(f, false);
      const auto full = workflow::read_speed_accuracy_file(f, true);
      // The two chapter studies have a full grid beyond the reduced default; others may not.
      const std::string name = fs::path(f).filename().string();
      if (name == "couette.json" || name == "silo.json") {
        EXPECT_GT(full.variants.size(), reduced.variants.size()) << f;
      }
      EXPECT_GE(reduced.variants.size(), 2u) << f;
      EXPECT_NO_THROW(workflow::campaign::expand_campaign(full.campaign)) << f;
    } catch (const std::exception& e) {
      ADD_FAILURE() << f << ": " << e.what();
    }
  }
}

TEST(ShippedFiles, FastPresetsStepAtHalfTheAccurateLine) {
  for (const std::string scene : {"couette", "silo"}) {
    const auto loaded = scenarios::load_scene_file(std::string(SFRDEM_SOURCE_DIR) + "/scenarios/" + scene + "/fast.json");
    const double tc = scenarios::pair_collision_scales(loaded.config).collision_time;
    EXPECT_NEAR(loaded.config.number("time.dt") / tc, 0.05, 0.0005) << scene;
  }
}

}  // namespace
}  // namespace sfrdem::testing
