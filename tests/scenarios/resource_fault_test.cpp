// Resource faults. A disk that fills up during a run (simulated with RLIMIT_FSIZE, which needs no
// privileges: a write beyond the limit fails with EFBIG as one beyond a full disk fails with ENOSPC)
// stops the run with an error naming the file and the cause, and keeps the last good checkpoint
// whole, so the run continues from it once there is room. A results folder that cannot be made is
// refused before anything runs.
#include "program_support.hpp"

#include "scenarios/run/scene_run.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <sys/resource.h>

namespace sfrdem::testing {
namespace {

namespace fs = std::filesystem;

// Runs the program with files limited to `max_bytes` each (rounded down to the shell's 512-byte
// blocks), its output in `log`; its exit status. SIGXFSZ is ignored, so that a write beyond the limit
// fails rather than kills the process (an ignored signal stays ignored across exec).
int run_with_file_limit(const std::vector<std::string>& args, rlim_t max_bytes, const std::string& log) {
  const std::string limited = "ulimit -f " + std::to_string(max_bytes / 512) + " && trap '' XFSZ && exec \"$0\" \"$@\"";
  std::vector<std::string> words{"-c", limited, SFRDEM_BINARY};
  words.insert(words.end(), args.begin(), args.end());
  return wait_for_exit(start_program("/bin/sh", words, log));
}

TEST(ResourceFaults, AFullDiskStopsTheRunAndKeepsItsLastGoodCheckpoint) {
  const std::string root = fresh_folder("full-disk");
  const std::string scene = write_json_file(root, "silo.json", quick_silo());
  // The checkpoint grows as the run goes (its tables and accumulators): measure it early and at the end.
  const auto early = run_sfrdem({"run", scene, "--out", root + "/early", "--stop-at", "1.5"});
  ASSERT_EQ(early.exit_code, 130) << early.output;
  const auto whole = run_sfrdem({"run", scene, "--out", root + "/whole"});
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  const auto first = fs::file_size(root + "/early/checkpoint.bin"), last = fs::file_size(root + "/whole/checkpoint.bin");
  ASSERT_GT(last, first + 100) << "the checkpoint does not grow: this test needs another way to fill the disk";

  const std::string dir = root + "/full", log = root + "/full.log";
  const int status = run_with_file_limit({"run", scene, "--out", dir}, (first + last) / 2, log);
  const std::string said = read_text(log);
  EXPECT_NE(status, 0) << said;
  EXPECT_NE(status, 130) << said;
  EXPECT_NE(said.find("checkpoint.bin"), std::string::npos) << said;
  EXPECT_NE(said.find("File too large"), std::string::npos) << "the cause is named: " << said;
  // The last good checkpoint is whole, no partial file is left, and the manifest says what happened.
  EXPECT_NO_THROW(scenarios::SceneRun::check_checkpoint(dir));
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  EXPECT_EQ(read_json(dir + "/manifest.json")["status"].get<std::string>().rfind("failed", 0), 0u);

  // With room again, it resumes to the result of the run that never ran out of it.
  const auto resumed = run_sfrdem({"run", scene, "--resume", dir});
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
  for (const std::string file : {"profiles.csv", "width.csv", "thermo.csv"})
    EXPECT_EQ(read_text(dir + "/" + file), read_text(root + "/whole/" + file)) << file;
}

TEST(ResourceFaults, AResultsFolderThatCannotBeMadeIsRefusedBeforeTheRun) {
  const std::string root = fresh_folder("unwritable");
  const std::string scene = write_json_file(root, "silo.json", quick_silo());
  // A folder below a plain file cannot be made, even by root (who may write anywhere else).
  const auto r = run_sfrdem({"run", scene, "--out", scene + "/results"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(scene + "/results: cannot make the results folder"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("silo: "), std::string::npos) << "nothing ran: " << r.output;
}

}  // namespace
}  // namespace sfrdem::testing
