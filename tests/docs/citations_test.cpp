// The repository documents everything it cites: every "docs/physics/dem.md §4.3" (or D10, S2) in the
// sources, help texts, scene files and docs names a file and a section that exist, every relative
// Markdown link leads to a file, and nothing outside the benchmarks' path options points at the
// specification folder beside the repository, which a clone does not have.
#include "text_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kSource = SFRDEM_SOURCE_DIR;

using sfrdem::testing::read_text;

// The project's own text files: what a clone holds, without build folders or run results.
std::vector<fs::path> project_text_files() {
  static const std::set<std::string> kFolders = {"app",    "bench",    "campaigns", "docs",    "engine",
                                                 "examples", "io",     "measure",   "scenarios", "sfr",
                                                 "studies",  "tests",  "tools"};
  static const std::set<std::string> kExtensions = {".cpp", ".hpp", ".md", ".py", ".json", ".sh", ".txt"};
  std::vector<fs::path> files = {kSource / "README.md", kSource / "CMakeLists.txt"};
  for (const std::string& folder : kFolders) {
    for (const auto& entry : fs::recursive_directory_iterator(kSource / folder)) {
      const fs::path& p = entry.path();
      if (entry.is_regular_file() && kExtensions.count(p.extension().string()) &&
          p.string().find("__pycache__") == std::string::npos)
        files.push_back(p);
    }
  }
  return files;
}

// Section numbers ("4", "4.3") from a page's headings ("## 4. Silo", "### 4.3 Drainage") and its
// labelled decisions ("**D10.", "**S2.").
std::set<std::string> labels_of(const fs::path& page) {
  std::set<std::string> labels;
  const std::string text = read_text(page);
  static const std::regex heading(R"((?:^|\n)#{2,4}\s+(\d+(?:\.\d+)*)\.?\s)");
  static const std::regex decision(R"(\*\*([DS]\d+)\.)");
  for (std::sregex_iterator m(text.begin(), text.end(), heading), end; m != end; ++m) labels.insert((*m)[1]);
  for (std::sregex_iterator m(text.begin(), text.end(), decision), end; m != end; ++m) labels.insert((*m)[1]);
  return labels;
}

std::string in_repository(const fs::path& p) { return fs::relative(p, kSource).string(); }

TEST(Citations, EveryCitedPhysicsSectionExists) {
  const std::map<std::string, fs::path> pages = {{"dem.md", kSource / "docs/physics/dem.md"},
                                                 {"sfr.md", kSource / "docs/physics/sfr.md"}};
  std::map<std::string, std::set<std::string>> labels;
  for (const auto& [name, path] : pages) {
    ASSERT_TRUE(fs::exists(path)) << path;
    labels[name] = labels_of(path);
    ASSERT_GT(labels[name].size(), 20u) << path << ": its headings were not read";
  }
  // A citation is the page's name and what follows it up to the end of the clause or the next path.
  static const std::regex citation(R"((?:physics/)?(dem|sfr)\.md([^)\n;:(/]{0,60}))");
  static const std::regex token(R"(§\s?(\d+(?:\.\d+)?)|\b([DS]\d+)\b)");
  int checked = 0;
  for (const fs::path& file : project_text_files()) {
    if (file.filename() == "citations_test.cpp") continue;
    const std::string text = read_text(file);
    for (std::sregex_iterator c(text.begin(), text.end(), citation), end; c != end; ++c) {
      const std::string page = (*c)[1].str() + ".md";
      const std::string tail = (*c)[2];
      for (std::sregex_iterator t(tail.begin(), tail.end(), token); t != end; ++t) {
        const std::string label = (*t)[1].matched ? (*t)[1].str() : (*t)[2].str();
        EXPECT_TRUE(labels[page].count(label))
            << in_repository(file) << " cites " << page << " " << label << ", which has no such section";
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100) << "the citations were not found";
}

TEST(Citations, EveryRelativeMarkdownLinkLeadsToAFile) {
  static const std::regex link(R"(\]\(([^)#\s]+)(?:#[^)]*)?\))");
  int checked = 0;
  for (const fs::path& file : project_text_files()) {
    if (file.extension() != ".md") continue;
    const std::string text = read_text(file);
    for (std::sregex_iterator m(text.begin(), text.end(), link), end; m != end; ++m) {
      const std::string target = (*m)[1];
      if (target.find("://") != std::string::npos || target.rfind("mailto:", 0) == 0) continue;
      EXPECT_TRUE(fs::exists(file.parent_path() / target)) << in_repository(file) << " links to missing " << target;
      ++checked;
    }
  }
  EXPECT_GT(checked, 5);
}

TEST(Citations, OnlyBenchmarkPathOptionsMentionTheFolderBesideTheRepository) {
  const std::string beside = std::string("../") + "shared";
  for (const fs::path& file : project_text_files()) {
    if (in_repository(file).rfind("bench/", 0) == 0 || file.filename() == "citations_test.cpp") continue;
    EXPECT_EQ(read_text(file).find(beside), std::string::npos) << in_repository(file) << " mentions " << beside;
  }
}

}  // namespace
