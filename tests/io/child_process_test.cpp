// io::start_child: what a started program sees (its arguments without a shell, its environment with
// the replacements, its log) and how its end is reported.
#include "io/child_process.hpp"
#include "text_file.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>

namespace sfrdem::io {
namespace {

namespace fs = std::filesystem;

std::string fresh_log(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("sfrdem-child-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path log = dir / name;
  fs::remove(log);
  return log.string();
}

TEST(ChildProcess, ArgumentsReachTheProgramAsTheyAreAndOutputAndErrorsShareTheLog) {
  const std::string log = fresh_log("words.log");
  // A shell would expand $HOME and split at the spaces; no shell reads these words.
  const pid_t pid = start_child({"/bin/echo", {"it's a run; $(no)", "$HOME"}, log, false, {}});
  EXPECT_EQ(wait_for_child(pid), 0);
  EXPECT_EQ(testing::read_text(log), "it's a run; $(no) $HOME\n");

  const std::string both = fresh_log("both.log");
  EXPECT_EQ(wait_for_child(start_child({"/bin/sh", {"-c", "echo out; echo err >&2; exit 3"}, both, false, {}})), 3);
  EXPECT_EQ(testing::read_text(both), "out\nerr\n");
}

TEST(ChildProcess, ReplacementsTakeThePlaceOfInheritedVariablesAndTheRestIsInherited) {
  ::setenv("SFRDEM_CHILD_TEST_REPLACED", "inherited", 1);
  ::setenv("SFRDEM_CHILD_TEST_KEPT", "kept", 1);
  const std::string log = fresh_log("environment.log");
  const pid_t pid = start_child({"/bin/sh",
                                 {"-c", "env | grep '^SFRDEM_CHILD_TEST_' | sort"},
                                 log,
                                 false,
                                 {"SFRDEM_CHILD_TEST_REPLACED=replaced", "SFRDEM_CHILD_TEST_NEW=new"}});
  EXPECT_EQ(wait_for_child(pid), 0);
  EXPECT_EQ(testing::read_text(log),
            "SFRDEM_CHILD_TEST_KEPT=kept\nSFRDEM_CHILD_TEST_NEW=new\nSFRDEM_CHILD_TEST_REPLACED=replaced\n");
  ::unsetenv("SFRDEM_CHILD_TEST_REPLACED");
  ::unsetenv("SFRDEM_CHILD_TEST_KEPT");
}

TEST(ChildProcess, ALogIsAppendedToOrStartedAfresh) {
  const std::string log = fresh_log("appended.log");
  for (int k = 0; k < 2; ++k) EXPECT_EQ(wait_for_child(start_child({"/bin/echo", {"line"}, log, true, {}})), 0);
  EXPECT_EQ(testing::read_text(log), "line\nline\n");
  EXPECT_EQ(wait_for_child(start_child({"/bin/echo", {"alone"}, log, false, {}})), 0);
  EXPECT_EQ(testing::read_text(log), "alone\n");
}

TEST(ChildProcess, TheEndIsReportedAsExitStatusOr128PlusTheSignal) {
  const std::string log = fresh_log("end.log");
  EXPECT_EQ(wait_for_child(start_child({"/nonexistent/program", {}, log, false, {}})), 127);
  EXPECT_EQ(wait_for_child(start_child({"/bin/true", {}, "/nonexistent/folder/log", false, {}})), 126);
  // A name without a slash is looked up in PATH.
  EXPECT_EQ(wait_for_child(start_child({"true", {}, log, false, {}})), 0);
  const pid_t sleeper = start_child({"/bin/sleep", {"30"}, log, false, {}});
  // Its own process group, so that a Ctrl-C at the terminal does not reach it.
  EXPECT_EQ(::getpgid(sleeper), sleeper);
  ::kill(sleeper, SIGTERM);
  EXPECT_EQ(wait_for_child(sleeper), 128 + SIGTERM);
}

}  // namespace
}  // namespace sfrdem::io
