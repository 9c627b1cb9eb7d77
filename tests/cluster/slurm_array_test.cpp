// `sfrdem sweep --emit-slurm` on a real Slurm (local_slurm.hpp): submit.sh runs the campaign as two
// job arrays (the cases that make their packing, then those that reuse one) and a report job; every
// case runs once, the report gathers them, the results are a local sweep's to the byte, and a second
// submission skips every finished case. A case of the first array that fails cancels the second
// array instead of leaving it queued for ever, and the report still runs. Needs root (slurmd starts
// each job as its user).
#include "local_slurm.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <memory>
#include <regex>

namespace sfrdem::testing {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const std::vector<std::string> kCases{"mu-0.4_friction-0.3", "mu-0.6_friction-0.3", "mu-0.4_friction-0.5",
                                      "mu-0.6_friction-0.5"};

// The files of a case that its physics decides (not its timing): tables, comparison, packing.
std::map<std::string, std::string> physics_files(const std::string& case_dir) {
  std::map<std::string, std::string> out;
  for (const auto& entry : fs::directory_iterator(case_dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".csv" || name == "comparison.json" || name == "packing.dump")
      out[name] = read_text(entry.path().string());
  }
  return out;
}

// Every Slurm task's output of the array `job`, concatenated.
std::string task_outputs(const std::string& cluster_dir, const std::string& job) {
  std::string out;
  for (const auto& entry : fs::directory_iterator(cluster_dir + "/logs"))
    if (entry.path().filename().string().rfind("slurm-" + job + "_", 0) == 0) out += read_text(entry.path().string());
  return out;
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

struct Submitted {
  std::string cases_job, shared_packing_job, report_job;
};

Submitted submit(const LocalSlurm& slurm, const std::string& cluster_dir) {
  const ProgramResult r =
      run_program("/bin/bash", {cluster_dir + "/submit.sh"}, {slurm.environment(), std::string("SFRDEM=") + SFRDEM_BINARY});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::smatch m;
  Submitted s;
  if (std::regex_search(r.output, m, std::regex("cases: job array (\\d+)"))) s.cases_job = m[1];
  if (std::regex_search(r.output, m, std::regex("shared packings: job array (\\d+)"))) s.shared_packing_job = m[1];
  if (std::regex_search(r.output, m, std::regex("report: job (\\d+)"))) s.report_job = m[1];
  EXPECT_FALSE(s.cases_job.empty() || s.shared_packing_job.empty() || s.report_job.empty()) << r.output;
  return s;
}

// The campaign file of quick silos varied by `vary`, written into `dir`, and its Slurm files in
// dir/cluster; "" when the emission failed.
std::string emit(const std::string& dir, const json& vary) {
  const json campaign = {{"campaign", "slurm-array"}, {"base", quick_silo()}, {"vary", vary}};
  const std::string file = write_json_file(dir, "campaign.json", campaign);
  const auto emitted = run_sfrdem({"sweep", file, "--emit-slurm", dir + "/cluster", "--threads", "1", "--throughput", "1e7"});
  EXPECT_EQ(emitted.exit_code, 0) << emitted.output;
  return emitted.exit_code == 0 ? file : "";
}

class SlurmClusterEndToEnd : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const auto missing = LocalSlurm::missing_programs(); !missing.empty())
      FAIL() << missing.front() << " is not installed: tools/setup.sh installs slurmctld, slurmd, slurm-client and munge";
    if (::geteuid() != 0) GTEST_SKIP() << "slurmd starts jobs as their user, so it runs as root";
    slurm_ = std::make_unique<LocalSlurm>();
    ASSERT_TRUE(slurm_->up()) << slurm_->logs();
  }
  std::unique_ptr<LocalSlurm> slurm_;
};

TEST_F(SlurmClusterEndToEnd, ACampaignArrayRunsEveryCaseOnceAsALocalSweepWouldAndResubmittingSkipsThem) {
  const LocalSlurm& slurm = *slurm_;
  const std::string dir = fresh_folder("slurm-campaign"), cluster = dir + "/cluster";
  const std::string file = emit(dir, {{"drain.friction", {0.3, 0.5}}, {"contact.mu", {0.4, 0.6}}});
  ASSERT_FALSE(file.empty());

  const Submitted first = submit(slurm, cluster);
  ASSERT_TRUE(slurm.wait_for_empty_queue(300.0)) << slurm.logs();
  // Both arrays ran, the second after the first (it reuses the first's packings), each case once.
  const std::string ran = task_outputs(cluster, first.cases_job) + task_outputs(cluster, first.shared_packing_job);
  for (const auto& id : kCases) {
    EXPECT_EQ(count_of(ran, "case " + id + " on "), 1u) << id << "\n" << ran;
    EXPECT_EQ(read_json(cluster + "/cases/" + id + "/manifest.json")["status"], "finished") << id;
  }
  // The report job gathered them.
  const json gathered = read_json(cluster + "/campaign.json");
  ASSERT_EQ(gathered["cases"].size(), kCases.size());
  for (const auto& c : gathered["cases"]) EXPECT_EQ(c["status"], "finished") << c["id"];
  EXPECT_EQ(read_json(cluster + "/campaign_manifest.json")["status"], "finished");
  EXPECT_TRUE(fs::exists(cluster + "/report.md"));

  // The same campaign swept here gives the same bytes.
  const auto local = run_sfrdem({"sweep", file, "--out", dir + "/local", "--jobs", "2", "--threads", "1"});
  ASSERT_EQ(local.exit_code, 0) << local.output;
  for (const auto& id : kCases) {
    const auto on_slurm = physics_files(cluster + "/cases/" + id), here = physics_files(dir + "/local/cases/" + id);
    EXPECT_GE(on_slurm.size(), 3u) << id;
    EXPECT_TRUE(on_slurm == here) << id;
  }

  // Submitted again, every task finds its case finished and leaves it as it was.
  std::map<std::string, std::string> manifests;
  for (const auto& id : kCases) manifests[id] = read_text(cluster + "/cases/" + id + "/manifest.json");
  const Submitted second = submit(slurm, cluster);
  ASSERT_TRUE(slurm.wait_for_empty_queue(300.0)) << slurm.logs();
  const std::string skipped = task_outputs(cluster, second.cases_job) + task_outputs(cluster, second.shared_packing_job);
  for (const auto& id : kCases) {
    EXPECT_EQ(count_of(skipped, "case " + id + " has finished already"), 1u) << id << "\n" << skipped;
    EXPECT_EQ(read_text(cluster + "/cases/" + id + "/manifest.json"), manifests[id]) << id;
  }
  EXPECT_EQ(count_of(skipped, " threads\n"), 0u) << skipped;  // no task ran a case
}

TEST_F(SlurmClusterEndToEnd, AFailedPackingCancelsTheCasesThatWaitForItAndTheReportStillRuns) {
  const LocalSlurm& slurm = *slurm_;
  const std::string dir = fresh_folder("slurm-campaign-failing"), cluster = dir + "/cluster";
  // In the packings at max_speed 1e-6 no particle may move at all: the first health check fails it.
  const std::string file = emit(dir, {{"drain.friction", {0.3, 0.5}}, {"health.max_speed", {100.0, 1e-6}}});
  ASSERT_FALSE(file.empty());
  const std::string producer = "friction-0.3_max_speed-1e-06", waiting = "friction-0.5_max_speed-1e-06";
  ASSERT_EQ(read_text(cluster + "/cases.txt"), "friction-0.3_max_speed-100.0\n" + producer + "\n");

  const Submitted s = submit(slurm, cluster);
  // Without the cancellation the second array would wait in the queue for ever.
  ASSERT_TRUE(slurm.wait_for_empty_queue(120.0)) << slurm.logs();
  EXPECT_EQ(task_outputs(cluster, s.shared_packing_job), "");  // none of its tasks started
  const json gathered = read_json(cluster + "/campaign.json");
  std::map<std::string, std::string> status;
  for (const auto& c : gathered["cases"]) status[c["id"]] = c["status"];
  EXPECT_EQ(status["friction-0.3_max_speed-100.0"], "finished");
  EXPECT_EQ(status[producer].rfind("failed", 0), 0u) << status[producer];
  EXPECT_EQ(status[waiting], "not started");
  EXPECT_EQ(status["friction-0.5_max_speed-100.0"], "not started");
}

}  // namespace
}  // namespace sfrdem::testing
