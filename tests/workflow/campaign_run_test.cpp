// A whole campaign through `sfrdem sweep`: two cases sharing one packing run, the sweep is interrupted
// by SIGINT while the second runs (forwarded, so the case checkpoints), the same command resumes it
// without touching the finished case, and campaign.json and report.md gather both. A failing case is
// reported, blocks the case that needs its packing, and is not retried unless asked. A sweep whose
// program file is replaced midway (a rebuild) runs its remaining cases with its own code. A case
// whose checkpoint was damaged starts again.
#include "program_support.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>

namespace sfrdem::testing {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

TEST(CampaignEndToEnd, RunsIsInterruptedResumesAndAggregates) {
  const std::string dir = fresh_folder("campaign-run");
  // The second case drains long enough to be caught running.
  const json campaign = {{"campaign", "quick"},
                         {"base", quick_silo()},
                         {"cases", json::parse(R"([{"name": "short"},
                             {"name": "long", "drain.friction": 0.5, "drain.duration": 20,
                              "measure.window_end": 20}])")}};
  const std::string file = write_json_file(dir, "quick.json", campaign);
  const std::string out = dir + "/results";
  const std::vector<std::string> sweep{"sweep", file, "--out", out, "--jobs", "2", "--threads", "1", "--throughput", "1e7"};

  const pid_t first = start_sfrdem(sweep, dir + "/first.log");
  const std::string long_case = out + "/cases/long";
  // The long case starts only once the short one, which makes their packing, has finished.
  ASSERT_TRUE(wait_until([&] { return fs::exists(long_case + "/checkpoint.bin"); }, 120)) << read_text(dir + "/first.log");
  const json short_manifest = read_json(out + "/cases/short/manifest.json");
  EXPECT_EQ(short_manifest["status"], "finished");
  ::kill(first, SIGINT);
  EXPECT_EQ(wait_for_exit(first), 130) << read_text(dir + "/first.log");

  const json interrupted = read_json(long_case + "/manifest.json");
  EXPECT_EQ(interrupted["status"].get<std::string>().rfind("interrupted", 0), 0u) << interrupted["status"];
  EXPECT_EQ(interrupted["inputs"]["packing"]["method"], "file");
  const json stopped = read_json(out + "/campaign_manifest.json");
  EXPECT_EQ(stopped["status"].get<std::string>().rfind("interrupted", 0), 0u);
  EXPECT_EQ(stopped["cases"][0]["status"], "finished");
  EXPECT_EQ(stopped["cases"][1]["status"], "interrupted");
  EXPECT_EQ(stopped["cases"][1]["packing_from"], "short");
  EXPECT_EQ(stopped["shared_packings"][0]["made_by"], "short");
  EXPECT_FALSE(fs::exists(out + "/campaign.json"));  // the report waits for every case

  // The manifest says how far the checkpoint had come, and the plan prices the case at what is left.
  const double done = interrupted["progress"]["particle_steps"].get<double>();
  EXPECT_GT(done, 0.0);
  EXPECT_GT(interrupted["progress"]["simulated_tau"].get<double>(), 0.0);
  const double estimate = stopped["cases"][1]["estimated_particle_steps"].get<double>();
  std::vector<std::string> dry_run = sweep;
  dry_run.push_back("--dry-run");
  const auto plan = run_sfrdem(dry_run);
  EXPECT_EQ(plan.exit_code, 0) << plan.output;
  const auto row = plan.output.find("\n  long ");
  ASSERT_NE(row, std::string::npos) << plan.output;
  const std::string long_row = plan.output.substr(row + 1, plan.output.find('\n', row + 1) - row - 1);
  EXPECT_NE(long_row.find("to resume ("), std::string::npos) << long_row;
  EXPECT_NE(long_row.find(fmt::format("  {:.3g}  ", std::max(estimate - done, 0.0))), std::string::npos)
      << "left: " << estimate << " - " << done << " in\n" << long_row;

  const std::string short_before = read_text(out + "/cases/short/manifest.json");
  const auto short_time = fs::last_write_time(out + "/cases/short/manifest.json");
  const auto resumed = run_sfrdem(sweep);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("starting case long"), std::string::npos) << resumed.output;
  EXPECT_NE(resumed.output.find("resuming from its checkpoint"), std::string::npos) << resumed.output;
  EXPECT_EQ(resumed.output.find("starting case short"), std::string::npos) << resumed.output;
  EXPECT_TRUE(read_text(out + "/cases/short/manifest.json") == short_before);
  EXPECT_TRUE(fs::last_write_time(out + "/cases/short/manifest.json") == short_time);
  const json long_manifest = read_json(long_case + "/manifest.json");
  EXPECT_EQ(long_manifest["status"], "finished");
  EXPECT_EQ(long_manifest["resumed"].size(), 1u);

  const json results = read_json(out + "/campaign.json");
  ASSERT_EQ(results["cases"].size(), 2u);
  for (const auto& c : results["cases"]) {
    EXPECT_EQ(c["status"], "finished") << c["id"];
    EXPECT_TRUE(c["metrics"]["width2_slope"]["dem"].is_number()) << c["id"];
    EXPECT_TRUE(c["metrics"]["width2_slope"]["dem_uncertainty"].is_number()) << c["id"];
    EXPECT_TRUE(c["metrics"]["flow_rate"]["rate"].is_number()) << c["id"];
  }
  EXPECT_EQ(results["cases"][1]["parameters"]["drain.friction"], 0.5);
  const std::string report = read_text(out + "/report.md");
  EXPECT_NE(report.find("| short |"), std::string::npos) << report;
  EXPECT_NE(report.find("| long |"), std::string::npos) << report;
  EXPECT_EQ(read_json(out + "/campaign_manifest.json")["status"], "finished");

  // Run once more: nothing left to do.
  const auto again = run_sfrdem(sweep);
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(again.output.find("starting case"), std::string::npos) << again.output;
}

TEST(CampaignEndToEnd, AFailedCaseIsReportedBlocksItsPackingUsersAndIsRetriedOnlyWhenAsked) {
  const std::string dir = fresh_folder("campaign-failure");
  // An overlap limit no contact can keep: a physics failure at the first collisions.
  const json campaign = {{"campaign", "failing"},
                         {"base", quick_silo()},
                         {"cases", json::parse(R"([{"name": "stable"},
                             {"name": "unstable", "health.max_overlap": 1e-9},
                             {"name": "after", "health.max_overlap": 1e-9, "drain.friction": 0.5}])")}};
  const std::string file = write_json_file(dir, "failing.json", campaign);
  const std::string out = dir + "/results";
  const std::vector<std::string> sweep{"sweep", file, "--out", out, "--throughput", "1e7"};
  const auto first = run_sfrdem(sweep);
  EXPECT_EQ(first.exit_code, 3) << first.output;
  EXPECT_NE(first.output.find("case unstable failed (physics failure"), std::string::npos) << first.output;
  const json m = read_json(out + "/campaign_manifest.json");
  EXPECT_EQ(m["cases"][0]["status"], "finished");
  EXPECT_EQ(m["cases"][1]["status"].get<std::string>().rfind("failed: physics failure", 0), 0u) << m["cases"][1];
  EXPECT_EQ(m["cases"][2]["status"].get<std::string>().rfind("blocked", 0), 0u) << m["cases"][2];
  EXPECT_FALSE(fs::exists(out + "/cases/after"));
  // The report is written with what finished.
  EXPECT_EQ(read_json(out + "/campaign.json")["cases"][0]["status"], "finished");

  const auto unstable_time = fs::last_write_time(out + "/cases/unstable/manifest.json");
  const auto second = run_sfrdem(sweep);
  EXPECT_EQ(second.exit_code, 3) << second.output;
  EXPECT_EQ(second.output.find("starting case"), std::string::npos) << second.output;
  EXPECT_TRUE(fs::last_write_time(out + "/cases/unstable/manifest.json") == unstable_time);

  auto retry = sweep;
  retry.push_back("--retry-failed");
  const auto third = run_sfrdem(retry);
  EXPECT_EQ(third.exit_code, 3) << third.output;
  EXPECT_NE(third.output.find("starting case unstable"), std::string::npos) << third.output;
  EXPECT_EQ(third.output.find("starting case stable"), std::string::npos) << third.output;
}

TEST(CampaignEndToEnd, KeepsRunningItsOwnProgramWhenTheFileIsReplacedMidway) {
  // A user rebuilds sfrdem while a campaign runs: the build replaces the file the sweep was started
  // from. Here a copy of the program runs the sweep and, once the first case (long enough to be caught
  // running) has started, is replaced by a script that fails; the second case must still run the
  // sweep's own code and finish.
  const std::string dir = fresh_folder("campaign-rebuilt");
  const fs::path program = fs::path(dir) / "sfrdem";
  fs::create_directories(dir);
  fs::copy_file(SFRDEM_BINARY, program);
  const json campaign = {{"campaign", "rebuilt"},
                         {"base", quick_silo()},
                         {"cases", json::parse(R"([{"name": "first", "seed": 1, "drain.duration": 20, "measure.window_end": 20},
                             {"name": "second", "seed": 2}])")}};
  const std::string file = write_json_file(dir, "rebuilt.json", campaign);
  const std::string out = dir + "/results";
  const pid_t sweep = start_program(program.string(), {"sweep", file, "--out", out, "--jobs", "1", "--threads", "1",
                                                       "--throughput", "1e7"},
                                    dir + "/sweep.log");
  ASSERT_TRUE(wait_until([&] { return fs::exists(out + "/cases/first/manifest.json"); }, 120))
      << read_text(dir + "/sweep.log");
  fs::remove(program);  // as a linker does: the old file goes, a new one takes its name
  std::ofstream(program) << "#!/bin/sh\necho 'a rebuilt program' >&2\nexit 99\n";
  fs::permissions(program, fs::perms::owner_all);
  // The sweep makes a case's log just before it starts it: none yet, so the second starts after this.
  ASSERT_FALSE(fs::exists(out + "/logs/second.log")) << "the first case ended before the program was replaced";
  EXPECT_EQ(wait_for_exit(sweep), 0) << read_text(dir + "/sweep.log");
  const json m = read_json(out + "/campaign_manifest.json");
  ASSERT_EQ(m["cases"].size(), 2u) << m.dump(2);
  for (const auto& c : m["cases"]) EXPECT_EQ(c["status"], "finished") << c.dump();
}

TEST(CampaignEndToEnd, ACaseWhoseCheckpointIsDamagedStartsAgainAndEndsAsAnUninterruptedRun) {
  // A disk error or a half-copied folder damages an interrupted case's checkpoint: the sweep started
  // again must not resume from it (nor fail), but run the case from the start, to the same results.
  const std::string dir = fresh_folder("campaign-damaged-checkpoint");
  const json campaign = {{"campaign", "damaged"},
                         {"base", quick_silo()},
                         {"cases", json::parse(R"([{"name": "only", "drain.duration": 20, "measure.window_end": 20}])")}};
  const std::string file = write_json_file(dir, "damaged.json", campaign);
  const auto sweep_into = [&](const std::string& out) {
    return std::vector<std::string>{"sweep", file, "--out", out, "--jobs", "1", "--threads", "1", "--throughput", "1e7"};
  };
  const std::string whole = dir + "/whole", out = dir + "/results", checkpoint = out + "/cases/only/checkpoint.bin";
  ASSERT_EQ(run_sfrdem(sweep_into(whole)).exit_code, 0);

  const pid_t first = start_sfrdem(sweep_into(out), dir + "/first.log");
  ASSERT_TRUE(wait_until([&] { return fs::exists(checkpoint); }, 120)) << read_text(dir + "/first.log");
  ::kill(first, SIGINT);
  ASSERT_EQ(wait_for_exit(first), 130) << read_text(dir + "/first.log");
  {
    std::fstream bytes(checkpoint, std::ios::in | std::ios::out | std::ios::binary);
    const auto middle = static_cast<std::streamoff>(fs::file_size(checkpoint) / 2);
    bytes.seekg(middle);
    const char was = static_cast<char>(bytes.get());
    bytes.seekp(middle);
    bytes.put(static_cast<char>(was ^ 0x5a));  // one byte of the payload changed: its CRC-32 no longer holds
  }
  const auto again = run_sfrdem(sweep_into(out));
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("to restart"), std::string::npos) << "the plan says so: " << again.output;
  EXPECT_NE(again.output.find("starting case only"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("(starting again)"), std::string::npos) << again.output;
  EXPECT_EQ(again.output.find("resuming"), std::string::npos) << again.output;
  const json manifest = read_json(out + "/cases/only/manifest.json");
  EXPECT_EQ(manifest["status"], "finished");
  EXPECT_FALSE(manifest.contains("resumed")) << "a fresh start, not a resumption";
  for (const std::string f : {"profiles.csv", "width.csv", "flow_rate.csv", "thermo.csv"})
    EXPECT_TRUE(read_text(out + "/cases/only/" + f) == read_text(whole + "/cases/only/" + f)) << f;
}

}  // namespace
}  // namespace sfrdem::testing
