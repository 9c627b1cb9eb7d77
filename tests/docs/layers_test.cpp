// The layers of docs/architecture.md hold: each library folder includes only the folders beneath it
// (engine and sfr nothing of the project's, measure engine and sfr, io those and measure, scenarios
// all of them), and no library includes the program's app/. A file that breaks the rule is named with
// its line.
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
};

const std::set<std::string> kProjectFolders = {"app", "engine", "io", "measure", "scenarios", "sfr"};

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

}  // namespace
