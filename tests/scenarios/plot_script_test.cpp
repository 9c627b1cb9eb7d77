// The plot scripts are run with their arguments intact (no shell reads a folder's name), and a script
// that fails is reported with its own last words, its whole output kept in the folder's plots.log.
#include "scenarios/comparison/run_report.hpp"
#include "text_file.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

class PlotScript : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("sfrdem-plot-script-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "scripts" / "scene");
    // A folder name a shell would split and unquote.
    folder_ = root_ / "it's a run; $(no)";
    fs::create_directories(folder_);
    std::ofstream(root_ / "scripts" / "scene" / "echo.py")
        << "import sys\nopen(sys.argv[-1] + '/argv.txt', 'w').write('\\n'.join(sys.argv[1:]))\nprint('noise')\n";
    std::ofstream(root_ / "scripts" / "scene" / "fail.py")
        << "import sys\nprint('drawing', sys.argv[1:])\nraise SystemExit('no column width2_dem in profiles.csv')\n";
    const char* old = std::getenv("SFRDEM_SCRIPTS");
    had_scripts_ = old != nullptr;
    if (old) old_scripts_ = old;
    ::setenv("SFRDEM_SCRIPTS", (root_ / "scripts").c_str(), 1);
  }
  void TearDown() override {
    if (had_scripts_)
      ::setenv("SFRDEM_SCRIPTS", old_scripts_.c_str(), 1);
    else
      ::unsetenv("SFRDEM_SCRIPTS");
    fs::remove_all(root_);
  }
  fs::path root_, folder_;
  bool had_scripts_ = false;
  std::string old_scripts_;
};

TEST_F(PlotScript, GetsEveryArgumentAsItIsAndLeavesNoLogWhenItWorks) {
  ASSERT_TRUE(sfrdem::scenarios::run_plot_script("scene/echo.py", {"run", "a b"}, folder_.string()));
  EXPECT_EQ(sfrdem::testing::read_text(folder_ / "argv.txt"), "run\na b\n" + folder_.string());
  EXPECT_FALSE(fs::exists(folder_ / "plots.log"));
}

TEST_F(PlotScript, ThatFailsLeavesItsOutputInPlotsLog) {
  EXPECT_FALSE(sfrdem::scenarios::run_plot_script("scene/fail.py", {"campaign"}, folder_.string()));
  const std::string log = sfrdem::testing::read_text(folder_ / "plots.log");
  EXPECT_NE(log.find("drawing ['campaign'"), std::string::npos) << log;
  EXPECT_NE(log.find("no column width2_dem in profiles.csv"), std::string::npos) << log;
}

TEST_F(PlotScript, ThatIsMissingIsSkippedAndNoOlderFailureIsLeft) {
  std::ofstream(folder_ / "plots.log") << "an older failure\n";
  EXPECT_FALSE(sfrdem::scenarios::run_plot_script("scene/none.py", {"run"}, folder_.string()));
  EXPECT_FALSE(fs::exists(folder_ / "plots.log"));
}

}  // namespace
