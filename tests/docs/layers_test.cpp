// The layers of docs/architecture.md hold: each library folder includes only the folders beneath it
// (engine and sfr nothing of the project's, measure engine and sfr, io those and measure, scenarios
// those and io, workflow all of them), and no library includes the program's app/; only the program
// and the tests link workflow; and no code outside a scene's own folder names a scene, but for the
// exceptions listed below with their reasons. A file that breaks a rule is named with its line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>

namespace fs = std::filesystem;

namespace {

const fs::path kSource = SFRDEM_SOURCE_DIR;

// Each folder with the project folders its sources may include (its own included).
const std::map<std::string, std::set<std::string>> kMayInclude = {
    {"engine", {"engine"}},
    {"sfr", {"sfr"}},
    {"measure", {"measure", "engine", "sfr"}},
    {"io", {"io", "measure", "engine", "sfr"}},
    {"scenarios", {"scenarios", "io", "measure", "engine", "sfr"}},
    {"workflow", {"workflow", "scenarios", "io", "measure", "engine", "sfr"}},
};

const std::set<std::string> kProjectFolders = {"app", "engine", "io", "measure", "scenarios", "sfr", "workflow"};

TEST(Layers, EachLibraryIncludesOnlyTheLayersBeneathIt) {
  static const std::regex include(R"(^\s*#\s*include\s+"([a-z_]+)/)");
  int files = 0;
  for (const auto& [folder, allowed] : kMayInclude) {
    for (const auto& entry : fs::recursive_directory_iterator(kSource / folder)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
      ++files;
      std::ifstream in(entry.path());
      std::string line;
      for (int number = 1; std::getline(in, line); ++number) {
        std::smatch m;
        if (!std::regex_search(line, m, include) || !kProjectFolders.count(m[1])) continue;
        EXPECT_TRUE(allowed.count(m[1])) << fs::relative(entry.path(), kSource).string() << ":" << number << " includes "
                                         << m[1] << "/, which the " << folder << " layer may not (docs/architecture.md)";
      }
    }
  }
  EXPECT_GT(files, 100);
}

// Campaigns and studies run scenes; a scene, a measurement or the engine that could reach them would
// turn the layers upside down. So no CMakeLists.txt but the program's and the tests' links them.
TEST(Layers, OnlyTheProgramAndTheTestsLinkTheWorkflow) {
  const std::set<std::string> may_link = {"app/CMakeLists.txt", "tests/CMakeLists.txt", "workflow/CMakeLists.txt"};
  int lists = 0;
  for (auto it = fs::recursive_directory_iterator(kSource); it != fs::recursive_directory_iterator(); ++it) {
    const std::string file = fs::relative(it->path(), kSource).string();
    // Build folders, results and hidden folders hold no project CMakeLists.txt (and many files).
    if (it->is_directory() && (file.rfind("build", 0) == 0 || file == "results" || file[0] == '.')) {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file() || it->path().filename() != "CMakeLists.txt") continue;
    ++lists;
    if (may_link.count(file)) continue;
    std::ifstream in(it->path());
    std::string line;
    for (int number = 1; std::getline(in, line); ++number)
      EXPECT_EQ(line.find("sfrdem_workflow"), std::string::npos)
          << file << ":" << number << " links the workflow library, which only the program and the tests may "
          << "(docs/architecture.md)\n  " << line;
  }
  EXPECT_GE(lists, 8);
}

// Files outside the scenes' folders that may name a scene, and why. Shrink this list; never grow it
// without a reason a reviewer would accept.
const std::map<std::string, std::string> kMayNameAScene = {
    {"app/sfr_command.cpp", "the SFR's own geometries (sfrdem sfr couette | silo), not scenes"},
    {"app/sfr_output.cpp", "the SFR's own geometries, as above"},
    {"scenarios/scenario.hpp", "a comment's example of a scene name"},
};

TEST(Layers, NoCodeOutsideASceneFolderNamesAScene) {
  static const std::regex scene_name(R"re("(couette|silo|box)")re");
  const std::set<std::string> scene_files = {"scenarios/box_scenario.cpp"};
  int files = 0;
  for (const char* folder : {"app", "engine", "io", "measure", "sfr", "scenarios", "workflow", "python/sfrdem"}) {
    for (const auto& entry : fs::recursive_directory_iterator(kSource / folder)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".hpp" && ext != ".py")) continue;
      const std::string file = fs::relative(entry.path(), kSource).string();
      if (file.rfind("scenarios/couette/", 0) == 0 || file.rfind("scenarios/silo/", 0) == 0 || scene_files.count(file) ||
          kMayNameAScene.count(file))
        continue;
      ++files;
      std::ifstream in(entry.path());
      std::string line;
      for (int number = 1; std::getline(in, line); ++number)
        EXPECT_FALSE(std::regex_search(line, scene_name))
            << file << ":" << number << " names a scene outside its folder: give the scene a hook instead "
            << "(scenarios/scene_reporting.hpp, docs/architecture.md)\n  " << line;
    }
  }
  EXPECT_GT(files, 100);
  for (const auto& [file, reason] : kMayNameAScene) EXPECT_TRUE(fs::exists(kSource / file)) << file << ": " << reason;
}

}  // namespace
