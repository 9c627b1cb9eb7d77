// The `sfrdem sfr` command line, through the built program: bad parameters are refused with exit status
// 2 and a message naming the option; a good run writes its CSV and JSON.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

#ifdef SFRDEM_BINARY
const char* binary = SFRDEM_BINARY;
#else
const char* binary = "";
#endif

struct ProgramRun {
  int status;
  std::string output;
};

ProgramRun run(const std::string& arguments) {
  const std::filesystem::path log = std::filesystem::temp_directory_path() /
                                    ("sfrdem_cli_test_" + std::to_string(::getpid()) + ".log");
  const std::string command = std::string("'") + binary + "' " + arguments + " > '" + log.string() + "' 2>&1";
  const int raw = std::system(command.c_str());
  std::ifstream file(log);
  std::stringstream text;
  text << file.rdbuf();
  std::filesystem::remove(log);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, text.str()};
}

class SfrCommandLine : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::string(binary).empty() || !std::filesystem::exists(binary)) {
      GTEST_SKIP() << "sfrdem binary not built (" << binary << ")";
    }
  }
};

TEST_F(SfrCommandLine, RefusesBadParametersNamingTheOption) {
  const struct {
    const char* arguments;
    const char* option;
  } cases[] = {{"sfr couette --phi 95", "--phi"},
               {"sfr couette --phi 0", "--phi"},
               {"sfr couette --Ls 0", "--Ls"},
               {"sfr couette --Ls -2", "--Ls"},
               {"sfr couette --rin 60 --rout 40", "--rout"},
               {"sfr couette --fit-window 30,50", "--fit-window"},
               {"sfr couette --wall H3", "--wall"},
               {"sfr couette --drift-rule sideways", "--drift-rule"},
               {"sfr silo --phi 120", "--phi"},
               {"sfr silo --Ls 0", "--Ls"},
               {"sfr silo --heights 10,-5", "--heights"},
               {"sfr silo --equation hyperbolic", "--equation"}};
  for (const auto& c : cases) {
    const ProgramRun result = run(c.arguments);
    EXPECT_EQ(result.status, 2) << c.arguments << "\n" << result.output;
    EXPECT_NE(result.output.find(c.option), std::string::npos) << c.arguments << "\n" << result.output;
  }
}

TEST_F(SfrCommandLine, HelpDocumentsEveryOption) {
  const ProgramRun couette = run("sfr couette --help");
  EXPECT_EQ(couette.status, 0);
  for (const char* option : {"--rin", "--rout", "--phi", "--Ls", "--wall", "--fit-window", "--fit-quantity",
                             "--drift-rule", "--imbalance-force", "--influence", "--sw", "--overlap", "--out"}) {
    EXPECT_NE(couette.output.find(option), std::string::npos) << option;
  }
  EXPECT_NE(couette.output.find("rin + 5"), std::string::npos);  // the default window rule
  const ProgramRun silo = run("sfr silo --help");
  for (const char* option : {"--half-width-orifice", "--walls", "--heights", "--sw", "--equation", "--x-bin"}) {
    EXPECT_NE(silo.output.find(option), std::string::npos) << option;
  }
}

TEST_F(SfrCommandLine, WritesProfilesAndSummaries) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() /
                                    ("sfrdem_cli_test_out_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  const ProgramRun couette = run("sfr couette --rin 40 --rout 60 --phi 25 --Ls 4 --wall H1 --out '" + out.string() + "'");
  ASSERT_EQ(couette.status, 0) << couette.output;
  EXPECT_NE(couette.output.find("half_width"), std::string::npos);
  for (const char* name : {"couette_summary.json", "couette_profiles.json", "couette_profiles.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(out / name)) << name;
  }
  std::ifstream summary(out / "couette_summary.json");
  std::stringstream text;
  text << summary.rdbuf();
  for (const char* key : {"\"half_width\"", "\"half_width_linear\"", "\"half_width_angular\"", "\"drift_rule\"",
                          "\"imbalance_force\"", "\"influence\"", "\"sw\"", "\"fit_window\"", "\"fit_quantity\"",
                          "\"wall\"", "\"H1\"", "\"H2\""}) {
    EXPECT_NE(text.str().find(key), std::string::npos) << key;
  }
  const ProgramRun silo = run("sfr silo --out '" + out.string() + "'");
  ASSERT_EQ(silo.status, 0) << silo.output;
  std::ifstream silo_summary(out / "silo_summary.json");
  std::stringstream silo_text;
  silo_text << silo_summary.rdbuf();
  for (const char* key : {"\"width2_slope\"", "\"width2_intercept\"", "\"width2_by_height\"", "\"heights\""}) {
    EXPECT_NE(silo_text.str().find(key), std::string::npos) << key;
  }
  EXPECT_TRUE(std::filesystem::exists(out / "silo_profiles.csv"));
  EXPECT_FALSE(std::filesystem::exists(out / "silo_summary.json.tmp"));
  std::filesystem::remove_all(out);
}

}  // namespace
