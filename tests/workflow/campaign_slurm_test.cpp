// --emit-slurm: the case files, the case lists (cases that make their packing first, those that reuse
// one in a second array after them), a job-array script that passes `bash -n` and names every case,
// and a submit script; an array task run by hand runs its case, and skips it once finished.
#include "program_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

namespace sfrdem::testing {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

struct Emitted {
  std::string dir, campaign_file;
};

Emitted emit(const std::string& name, const json& blocks) {
  const std::string dir = fresh_folder(name);
  json campaign = blocks;
  campaign["campaign"] = name;
  campaign["base"] = quick_silo();
  Emitted e{dir + "/slurm", write_json_file(dir, "campaign.json", campaign)};
  const auto r = run_sfrdem({"sweep", e.campaign_file, "--emit-slurm", e.dir, "--threads", "3", "--throughput", "1e7"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return e;
}

TEST(CampaignSlurm, ScriptsPassBashAndNameEveryCase) {
  const auto e = emit("campaign-slurm", json::parse(R"({"vary": {"drain.friction": [0.3, 0.5], "contact.mu": [0.4, 0.6]}})"));
  // (The campaign is written from a sorted json object: contact.mu varies slowest.)
  const std::vector<std::string> first{"mu-0.4_friction-0.3", "mu-0.6_friction-0.3"},
      second{"mu-0.4_friction-0.5", "mu-0.6_friction-0.5"};
  EXPECT_EQ(lines(read_text(e.dir + "/cases.txt")), first);
  EXPECT_EQ(lines(read_text(e.dir + "/cases-shared-packing.txt")), second);
  for (const auto& id : first) EXPECT_TRUE(fs::exists(e.dir + "/scenes/" + id + ".json")) << id;
  for (const auto& id : second) EXPECT_TRUE(fs::exists(e.dir + "/scenes/" + id + ".json")) << id;
  EXPECT_TRUE(fs::exists(e.dir + "/campaign_manifest.json"));
  EXPECT_FALSE(fs::exists(e.dir + "/cases"));  // nothing ran

  for (const char* script : {"sweep.slurm", "submit.sh"}) {
    const auto check = run_program("/bin/bash", {"-n", e.dir + "/" + script});
    EXPECT_EQ(check.exit_code, 0) << script << ": " << check.output;
  }
  const std::string sweep = read_text(e.dir + "/sweep.slurm");
  for (const auto& id : first) EXPECT_NE(sweep.find(id), std::string::npos) << id;
  for (const auto& id : second) EXPECT_NE(sweep.find(id), std::string::npos) << id;
  EXPECT_NE(sweep.find("#SBATCH --array=0-1\n"), std::string::npos);
  EXPECT_NE(sweep.find("#SBATCH --cpus-per-task=3\n"), std::string::npos);
  EXPECT_TRUE(std::regex_search(sweep, std::regex("#SBATCH --time=\\d\\d:\\d\\d:00\n")));
  // #SBATCH lines count only before the first command.
  const auto first_command = sweep.find("\nset -euo pipefail");
  EXPECT_LT(sweep.rfind("#SBATCH"), first_command);
  const std::string submit = read_text(e.dir + "/submit.sh");
  EXPECT_NE(submit.find("--array=0-1 --dependency=afterok:$first --kill-on-invalid-dep=yes sweep.slurm cases-shared-packing.txt"), std::string::npos)
      << submit;
  EXPECT_NE(submit.find("--report-only"), std::string::npos);
}

TEST(CampaignSlurm, WithoutSharingThereIsOneArray) {
  const auto e = emit("campaign-slurm-one", json::parse(R"({"vary": {"contact.mu": [0.4, 0.5, 0.6]}})"));
  EXPECT_EQ(lines(read_text(e.dir + "/cases.txt")).size(), 3u);
  EXPECT_FALSE(fs::exists(e.dir + "/cases-shared-packing.txt"));
  EXPECT_NE(read_text(e.dir + "/sweep.slurm").find("#SBATCH --array=0-2\n"), std::string::npos);
  EXPECT_EQ(read_text(e.dir + "/submit.sh").find("afterok"), std::string::npos);
}

TEST(CampaignSlurmEndToEnd, AnArrayTaskRunsItsCaseOnceAndTheReportGathersIt) {
  const auto e = emit("campaign-slurm-task", json::parse(R"({"vary": {"contact.mu": [0.4, 0.6]}})"));
  const std::vector<std::string> task_environment{"SLURM_ARRAY_TASK_ID=1", std::string("SFRDEM=") + SFRDEM_BINARY};
  const auto task = run_program("/bin/bash", {e.dir + "/sweep.slurm", "cases.txt"}, task_environment);
  EXPECT_EQ(task.exit_code, 0) << task.output;
  EXPECT_EQ(read_json(e.dir + "/cases/mu-0.6/manifest.json")["status"], "finished");
  EXPECT_FALSE(fs::exists(e.dir + "/cases/mu-0.4"));
  const auto again = run_program("/bin/bash", {e.dir + "/sweep.slurm", "cases.txt"}, task_environment);
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("case mu-0.6 has finished already"), std::string::npos) << again.output;
  // The report job: one finished case, one not started.
  const auto report = run_sfrdem({"sweep", e.campaign_file, "--out", e.dir, "--report-only"});
  EXPECT_EQ(report.exit_code, 0) << report.output;
  const json campaign = read_json(e.dir + "/campaign.json");
  EXPECT_EQ(campaign["cases"][0]["status"], "not started");
  EXPECT_EQ(campaign["cases"][1]["status"], "finished");
  EXPECT_TRUE(campaign["cases"][1]["metrics"]["width2_slope"]["dem"].is_number());
  // The report also brings the campaign manifest, which no task writes, up to date.
  const json manifest = read_json(e.dir + "/campaign_manifest.json");
  EXPECT_EQ(manifest["cases"][0]["status"], "pending");
  EXPECT_EQ(manifest["cases"][1]["status"], "finished");
  EXPECT_EQ(manifest["status"], "emitted for Slurm");
  // Once the other task has run too, the campaign is finished.
  const auto first = run_program("/bin/bash", {e.dir + "/sweep.slurm", "cases.txt"},
                                 {"SLURM_ARRAY_TASK_ID=0", std::string("SFRDEM=") + SFRDEM_BINARY});
  EXPECT_EQ(first.exit_code, 0) << first.output;
  EXPECT_EQ(run_sfrdem({"sweep", e.campaign_file, "--out", e.dir, "--report-only"}).exit_code, 0);
  const json done = read_json(e.dir + "/campaign_manifest.json");
  EXPECT_EQ(done["cases"][0]["status"], "finished");
  EXPECT_EQ(done["status"], "finished");
}

}  // namespace
}  // namespace sfrdem::testing
