// kill -9 at any moment. Real runs of the program (a scene, and a campaign of two cases) are killed
// with SIGKILL again and again at moments spread over the run (packing, drain, checkpoint and output
// writes, the final report) and continued: a scene with --resume, a campaign by starting the sweep
// again. After every kill the folder holds only whole files (a manifest that parses, a checkpoint
// that passes its checksum; a killed writer's NAME.tmp.PID is the only partial file, and a resume
// removes it), and the results at the end equal those of a run never interrupted, byte for byte.
// (The plots are left out, as in every campaign test: program_support.hpp.)
#include "program_support.hpp"

#include "scenarios/run/scene_run.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <vector>

namespace sfrdem::testing {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Waits up to `seconds` for the process; kills it with SIGKILL if it still runs. Its exit status,
// or -1 when it was killed.
int wait_or_kill(pid_t pid, double seconds) {
  const auto until = Clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  while (Clock::now() < until) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -2;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

double run_to_the_end(const std::vector<std::string>& args, const std::string& log) {
  const auto start = Clock::now();
  EXPECT_EQ(wait_or_kill(start_sfrdem(args, log), 600.0), 0) << read_text(log);
  return std::chrono::duration<double>(Clock::now() - start).count();
}

bool is_temporary(const fs::path& p) { return p.filename().string().find(".tmp.") != std::string::npos; }

// What must hold after any kill: no file the run will trust is partial.
void expect_only_whole_files(const fs::path& dir, const std::string& when) {
  if (!fs::exists(dir)) return;  // killed before it made its folder
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file() || is_temporary(e.path())) continue;
    const fs::path& p = e.path();
    const std::string name = p.filename().string();
    if (p.extension() == ".json") {
      EXPECT_TRUE(nlohmann::json::accept(read_text(p.string()))) << when << ": " << p << " is not whole JSON";
    } else if (p.extension() == ".csv" || p.extension() == ".md") {
      const std::string text = read_text(p.string());
      EXPECT_TRUE(!text.empty() && text.back() == '\n') << when << ": " << p << " ends mid-line";
    } else if (name == "checkpoint.bin") {
      EXPECT_NO_THROW(scenarios::SceneRun::check_checkpoint(p.parent_path().string())) << when;
    }
  }
}

std::size_t temporaries_under(const fs::path& dir) {
  std::size_t n = 0;
  if (!fs::exists(dir)) return n;
  for (const auto& e : fs::recursive_directory_iterator(dir)) n += is_temporary(e.path()) ? 1 : 0;
  return n;
}

std::string last_snapshot(const fs::path& dir) {
  std::string last;
  for (const auto& e : fs::directory_iterator(dir / "snapshots")) last = std::max(last, e.path().filename().string());
  return "snapshots/" + last;
}

void expect_same_results(const fs::path& whole, const fs::path& killed) {
  for (const std::string file : {"profiles.csv", "width.csv", "flow_rate.csv", "thermo.csv", "comparison_profiles.csv",
                                 "comparison.json"})
    EXPECT_TRUE(read_text((whole / file).string()) == read_text((killed / file).string())) << killed / file;
  const std::string snapshot = last_snapshot(whole);
  EXPECT_EQ(snapshot, last_snapshot(killed));
  EXPECT_TRUE(read_text((whole / snapshot).string()) == read_text((killed / snapshot).string())) << snapshot;
}

// The campaign tests' quick silo with snapshots and a checkpoint every 0.5 tau, so that most kills
// have one to return to.
fs::path write_scene(const fs::path& dir, const std::string& name, int seed) {
  auto scene = quick_silo();
  scene["measure"]["write_snapshots"] = true;
  scene["output"]["checkpoint_every"] = 0.5;
  scene["seed"] = seed;
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file) << scene.dump(2);
  return file;
}

// The k-th kill comes after this share of an uninterrupted run's wall time: early kills land in the
// packing and the first checkpoints, later ones in the drain, the output writes and the report; the
// share grows, so that the chain of runs always ends.
double kill_share(int k) { return 0.06 + 0.03 * k; }

TEST(KillResume, SceneKilledAtManyMomentsEndsAsIfNeverStopped) {
  const fs::path root = fresh_folder("kill-scene");
  const fs::path scene = write_scene(root, "silo.json", 1);
  const std::string log = (root / "log.txt").string();
  const fs::path whole = root / "whole", killed = root / "killed";
  const double wall = run_to_the_end({"run", scene.string(), "--out", whole.string(), "--threads", "1"}, log);

  int kills = 0, resumes = 0;
  for (int attempt = 0; attempt < 40; ++attempt) {
    // A kill before the first checkpoint (or before the manifest) leaves nothing to resume from:
    // such a run is started again, as a campaign does.
    const bool resumable = fs::exists(killed / "manifest.json") && fs::exists(killed / "checkpoint.bin");
    std::vector<std::string> args{"run", scene.string()};
    if (resumable) args.insert(args.end(), {"--resume", killed.string(), "--threads", attempt % 2 ? "2" : "1"});
    else args.insert(args.end(), {"--out", killed.string(), "--force", "--threads", "1"});
    resumes += resumable ? 1 : 0;
    const int status = wait_or_kill(start_sfrdem(args, log), wall * kill_share(attempt));
    if (status == 0) break;
    ASSERT_EQ(status, -1) << "the run failed by itself:\n" << read_text(log);
    ++kills;
    expect_only_whole_files(killed, "after kill " + std::to_string(kills));
  }
  EXPECT_GE(kills, 5);
  EXPECT_GE(resumes, 3);
  EXPECT_EQ(nlohmann::json::parse(read_text((killed / "manifest.json").string()))["status"], "finished");
  EXPECT_EQ(temporaries_under(killed), 0u);
  expect_same_results(whole, killed);
}

// A long run can be watched: thermo.csv gains its rows as the run goes (not only at the end), and the
// results folder's run.log says what the run said, with how each part of it ended.
TEST(KillResume, ThermoAndRunLogGrowWhileTheRunGoes) {
  const fs::path root = fresh_folder("growing-files");
  const fs::path scene = write_scene(root, "silo.json", 3);
  const fs::path dir = root / "run";
  const std::string log = (root / "log.txt").string();
  const pid_t pid = start_sfrdem({"run", scene.string(), "--out", dir.string(), "--stop-at", "6"}, log);
  // Seen while the program still runs: at least three rows past the header.
  std::string thermo_while_running, run_log_while_running;
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    const std::string text = fs::exists(dir / "thermo.csv") ? read_text((dir / "thermo.csv").string()) : "";
    if (std::count(text.begin(), text.end(), '\n') >= 4 && text.back() == '\n') {
      thermo_while_running = text;
      run_log_while_running = read_text((dir / "run.log").string());
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 130) << read_text(log);  // stopped at t = 6 with a checkpoint
  ASSERT_FALSE(thermo_while_running.empty()) << "thermo.csv had no rows while the run went";
  EXPECT_NE(run_log_while_running.find("silo '" + scene.string() + "' -> " + dir.string()), std::string::npos)
      << run_log_while_running;

  const auto resumed = run_sfrdem({"run", scene.string(), "--resume", dir.string()});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  const std::string thermo = read_text((dir / "thermo.csv").string());
  EXPECT_EQ(thermo.rfind(thermo_while_running, 0), 0u) << "the rows seen early are the final file's first rows";
  EXPECT_GT(thermo.size(), thermo_while_running.size());
  // Both parts of the run, in order, each with its end; the terminal's lines carry their level.
  const std::string run_log = read_text((dir / "run.log").string());
  const auto interrupted = run_log.find("] warning: " + dir.string() + ": interrupted");
  const auto resuming = run_log.find("(resuming)");
  const auto finished = run_log.find("] info: " + dir.string() + ": finished");
  EXPECT_NE(interrupted, std::string::npos) << run_log;
  EXPECT_NE(resuming, std::string::npos) << run_log;
  EXPECT_NE(finished, std::string::npos) << run_log;
  EXPECT_TRUE(interrupted < resuming && resuming < finished) << run_log;
  EXPECT_NE(resumed.output.find("] info: silo: "), std::string::npos) << resumed.output;
}

TEST(KillResume, CampaignKilledAndStartedAgainFinishesEveryCaseOnce) {
  const fs::path root = fresh_folder("kill-campaign");
  write_scene(root, "base.json", 1);
  const nlohmann::json campaign = {{"campaign", "kill"},
                                   {"description", "two tiny silos, killed and started again"},
                                   {"base", "base.json"},
                                   {"cases", {{{"name", "a"}, {"seed", 1}}, {{"name", "b"}, {"seed", 2}}}}};
  const fs::path file = root / "kill.json";
  std::ofstream(file) << campaign.dump(2);
  const std::string log = (root / "log.txt").string();
  const fs::path whole = root / "whole", killed = root / "killed";
  const std::vector<std::string> base_args{"sweep", file.string(), "--jobs", "1", "--threads", "1", "--throughput", "1e6"};
  auto sweep_into = [&](const fs::path& out) {
    auto args = base_args;
    args.insert(args.end(), {"--out", out.string()});
    return args;
  };
  const double wall = run_to_the_end(sweep_into(whole), log);

  int kills = 0;
  for (int attempt = 0; attempt < 40; ++attempt) {
    const int status = wait_or_kill(start_sfrdem(sweep_into(killed), log), wall * kill_share(attempt));
    if (status == 0) break;
    ASSERT_EQ(status, -1) << "the sweep failed by itself:\n" << read_text(log);
    ++kills;
  }
  EXPECT_GE(kills, 5);
  const auto manifest = nlohmann::json::parse(read_text((killed / "campaign_manifest.json").string()));
  EXPECT_EQ(manifest["status"], "finished") << manifest.dump(2);
  for (const std::string id : {"a", "b"}) {
    const fs::path case_dir = killed / "cases" / id;
    SCOPED_TRACE(case_dir.string());
    EXPECT_EQ(nlohmann::json::parse(read_text((case_dir / "manifest.json").string()))["status"], "finished");
    EXPECT_EQ(temporaries_under(case_dir), 0u);
    expect_same_results(whole / "cases" / id, case_dir);
  }
  ASSERT_EQ(manifest["cases"].size(), 2u) << manifest.dump(2);
  for (const auto& c : manifest["cases"]) EXPECT_EQ(c["status"], "finished") << c;
}

}  // namespace
}  // namespace sfrdem::testing
