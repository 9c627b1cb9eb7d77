// The registry, the schema listing and the command line's handling of bad input.
#include "scene_runner.hpp"

#include "io/config_error.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>

namespace sfrdem::testing {
namespace {

TEST(Registry, ListsTheChapterScenesWithDescriptions) {
  std::vector<std::string> names;
  for (const auto* t : scenarios::ScenarioRegistry::all()) {
    names.push_back(t->name);
    EXPECT_FALSE(t->description.empty()) << t->name;
  }
  for (const char* expected : {"box", "couette", "silo"})
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
}

TEST(Registry, EverySchemaKeyHasDocumentationAndADefaultOrIsRequired) {
  for (const auto* t : scenarios::ScenarioRegistry::all()) {
    const io::Schema schema = t->schema();
    ASSERT_FALSE(schema.keys().empty()) << t->name;
    for (const auto& key : schema.keys()) {
      EXPECT_FALSE(key.doc.empty()) << t->name << ": " << key.path;
      EXPECT_TRUE(key.required || key.nullable || !key.default_value.is_null()) << t->name << ": " << key.path;
    }
    // The listing shows every key with its default and its documentation.
    const std::string listing = schema.describe();
    for (const auto& key : schema.keys()) EXPECT_NE(listing.find(key.path), std::string::npos) << key.path;
  }
}

// A run's recorded inputs are already resolved: read again they are the same, so a run this build
// began always resumes. Checked on every shipped scene: the fast forms and the examples.
TEST(Registry, RecordedInputsReadAgainAreUnchanged) {
  const std::string source = SFRDEM_SOURCE_DIR;
  std::vector<std::filesystem::path> files;
  for (const auto& folder : std::filesystem::directory_iterator(source + "/scenarios"))
    if (std::filesystem::exists(folder.path() / "fast.json")) files.push_back(folder.path() / "fast.json");
  for (const auto& example : std::filesystem::directory_iterator(source + "/examples"))
    if (example.path().extension() == ".json") files.push_back(example.path());
  std::set<std::string> scenes;
  for (const auto& file : files) {
    const nlohmann::json recorded = scenarios::load_scene_file(file.string()).config.json();
    EXPECT_EQ(scenarios::recorded_inputs_as_read_now(recorded), recorded) << file;
    scenes.insert(recorded["scenario"].get<std::string>());
  }
  EXPECT_EQ(scenes, (std::set<std::string>{"box", "couette", "silo"}));
}

// One bad input: it must be refused with the file, the JSON path and a reason.
void expect_refused(nlohmann::json scene, const std::string& path, const std::string& reason_part) {
  try {
    scenarios::load_scene(scene, "bad.json");
    FAIL() << "accepted: " << scene.dump();
  } catch (const io::ConfigError& e) {
    EXPECT_EQ(e.file(), "bad.json");
    EXPECT_EQ(e.path(), path) << e.what();
    EXPECT_NE(e.reason().find(reason_part), std::string::npos) << e.what();
  }
}

TEST(BadInput, UnknownScenarioNamesTheKnownOnes) {
  expect_refused({{"scenario", "hopper"}}, "scenario", "known: box, couette, silo");
}
TEST(BadInput, UnknownKey) { expect_refused({{"scenario", "silo"}, {"geometry", {{"widht", 3}}}}, "geometry.widht", "unknown key"); }
TEST(BadInput, WrongType) { expect_refused({{"scenario", "silo"}, {"particles", {{"count", "many"}}}}, "particles.count", "integer"); }
TEST(BadInput, OutOfRange) { expect_refused({{"scenario", "silo"}, {"contact", {{"mu", -0.1}}}}, "contact.mu", "out of range"); }
TEST(BadInput, UnknownChoice) {
  expect_refused({{"scenario", "couette"}, {"contact", {{"law", "hertzian"}}}}, "contact.law", "allowed: hertz, hooke");
}
TEST(BadInput, OrificeWiderThanTheSilo) {
  expect_refused({{"scenario", "silo"}, {"geometry", {{"half_width", 5}, {"orifice_half_width", 6}}}},
                 "geometry.orifice_half_width", "narrower than the silo");
}
TEST(BadInput, InnerRadiusNotInsideOuter) {
  expect_refused({{"scenario", "couette"}, {"geometry", {{"inner_radius", 60}, {"outer_radius", 60}}}},
                 "geometry.inner_radius", "smaller than r_out");
}
TEST(BadInput, WedgeAngleOutsideTheCircle) {
  expect_refused({{"scenario", "couette"}, {"geometry", {{"wedge_angle", 0}}}}, "geometry.wedge_angle", "out of range");
  expect_refused({{"scenario", "couette"}, {"geometry", {{"wedge_angle", 400}}}}, "geometry.wedge_angle", "out of range");
}
TEST(BadInput, FillInnerRadiusOnlyForPoursAndClearOfTheAxis) {
  expect_refused({{"scenario", "couette"}, {"packing", {{"method", "generate"}}}, {"geometry", {{"fill_inner_radius", 20}}}},
                 "geometry.fill_inner_radius", "poured packings only");
  expect_refused({{"scenario", "couette"}, {"geometry", {{"fill_inner_radius", 38}}}}, "geometry.fill_inner_radius",
                 "must not exceed r_in - band");
  // 30 degrees at r = 4 d is a chord of 2.07 d, less than 2 (d + skin) = 2.2 d.
  expect_refused({{"scenario", "couette"}, {"geometry", {{"wedge_angle", 30}, {"fill_inner_radius", 4}}}},
                 "geometry.fill_inner_radius", "too close to the axis");
}

// Found by the fuzz harness's long mode: a frame interval scaled by 1e-9, or a shear or drain a billion
// times longer, asked the profiles for a time block per frame pair and failed with std::bad_alloc.
TEST(BadInput, MoreFramesThanTheProfilesCanHold) {
  expect_refused({{"scenario", "couette"}, {"measure", {{"snapshot_every", 2e-9}}}}, "measure.snapshot_every",
                 "frames over the shear");
  expect_refused({{"scenario", "couette"}, {"shear", {{"duration", 1e18}}}}, "measure.snapshot_every",
                 "frames over the shear");
  expect_refused({{"scenario", "silo"}, {"measure", {{"snapshot_every", 2e-9}}}}, "measure.snapshot_every",
                 "frames over the drain");
  expect_refused({{"scenario", "silo"}, {"measure", {{"blocks", 1000000000}}}}, "measure.blocks", "at most 100000");
}

// The engine refuses a particle nearer than twice (diameter + skin) = 2.2 d to its own periodic
// image once the run has begun; the scenes refuse such geometry up front.
TEST(BadInput, PeriodicImagesNearerThanTheInteractionRange) {
  expect_refused({{"scenario", "silo"}, {"geometry", {{"depth", 2}}}}, "geometry.depth", "twice the sum of the diameter");
  // A 10 degree wedge of a cell with r_in = 10 d: its innermost particles, at r_in - band = 6 d, are
  // 2 x 6 x sin(5 deg) = 1.05 d from their images.
  expect_refused({{"scenario", "couette"}, {"geometry", {{"wedge_angle", 10}, {"inner_radius", 10}}}},
                 "geometry.wedge_angle", "too close to the axis");
}

#ifdef SFRDEM_BINARY
int run_binary(const std::string& arguments) {
  const int status = std::system((std::string(SFRDEM_BINARY) + " " + arguments + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(CommandLine, BadInputExitsWithStatusTwoAndWritesNothing) {
  const std::string dir = fresh_folder("cli-bad");
  std::filesystem::create_directories(dir);
  const std::string scene = dir + "/scene.json";
  std::ofstream(scene) << R"({"scenario": "silo", "geometry": {"half_width": 5, "orifice_half_width": 6}})";
  EXPECT_EQ(run_binary("run " + scene + " --out " + dir + "/out"), 2);
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
  std::ofstream(scene) << R"({"scenario": "silo", "geometry": )";  // truncated: malformed JSON
  EXPECT_EQ(run_binary("run " + scene + " --out " + dir + "/out"), 2);
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
  EXPECT_EQ(run_binary("schema silo"), 0);
  EXPECT_EQ(run_binary("schema hopper"), 2);
  EXPECT_EQ(run_binary("list"), 0);
}

TEST(CommandLine, AFinishedFolderIsNotOverwrittenWithoutForce) {
  const std::string dir = fresh_folder("cli-finished");
  std::filesystem::create_directories(dir);
  const std::string scene = dir + "/box.json";
  std::ofstream(scene) << R"({"scenario": "box", "particles": {"lattice": {"hi": [3, 3, 3]}}, "run": {"steps": 10}})";
  ASSERT_EQ(run_binary("run " + scene + " --out " + dir + "/out"), 0);
  const std::string manifest = read_text(dir + "/out/manifest.json");
  EXPECT_NE(manifest.find("\"finished\""), std::string::npos);
  EXPECT_EQ(run_binary("run " + scene + " --out " + dir + "/out"), 2);
  EXPECT_EQ(read_text(dir + "/out/manifest.json"), manifest);  // untouched
  EXPECT_EQ(run_binary("run " + scene + " --out " + dir + "/out --force"), 0);
}
#endif

}  // namespace
}  // namespace sfrdem::testing
