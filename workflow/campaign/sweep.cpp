#include "workflow/campaign/sweep.hpp"

#include "io/config.hpp"
#include "io/config_error.hpp"
#include "io/run_log.hpp"
#include "workflow/campaign/campaign_cost.hpp"
#include "workflow/campaign/campaign_expansion.hpp"
#include "workflow/campaign/campaign_folder.hpp"
#include "workflow/campaign/campaign_report.hpp"
#include "workflow/campaign/campaign_runner.hpp"
#include "workflow/campaign/slurm_script.hpp"
#include "workflow/campaign/throughput_calibration.hpp"
#include "scenarios/usable_cores.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <fcntl.h>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sys/file.h>
#include <thread>
#include <unistd.h>

namespace sfrdem::workflow::campaign {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* state_name(CaseState s) {
  switch (s) {
    case CaseState::finished: return "finished";
    case CaseState::failed: return "failed";
    case CaseState::resumable: return "to resume";
    case CaseState::restartable: return "to restart";
    default: return "to run";
  }
}

// One sweep per folder at a time: two would start the same cases twice. The lock's descriptor is
// inherited by the cases on purpose (no O_CLOEXEC), so that a sweep killed outright keeps the folder
// locked until its cases have ended; they end soon, since a case gets SIGTERM when its sweep dies
// (case_processes.cpp) and stops at a checkpoint. A sweep started again meanwhile waits for that.
class SweepLock {
 public:
  explicit SweepLock(const std::string& root) {
    const std::string path = root + "/.sweep.lock";
    fd_ = ::open(path.c_str(), O_CREAT | O_RDWR, 0644);
    if (fd_ < 0) throw io::ConfigError(root, "", "cannot open " + path);
    constexpr int kWaitSeconds = 120;
    for (int waited = 0; ::flock(fd_, LOCK_EX | LOCK_NB) != 0; ++waited) {
      if (waited == 0) spdlog::info("sweep: {} is held, by the cases of a sweep that is stopping or by another sweep; waiting", path);
      if (waited == kWaitSeconds)
        throw io::ConfigError(root, "", "another sweep is running in this folder (it holds " + path + ")");
      std::this_thread::sleep_for(std::chrono::seconds(1));
    }
  }
  ~SweepLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  SweepLock(const SweepLock&) = delete;
  SweepLock& operator=(const SweepLock&) = delete;

 private:
  int fd_ = -1;
};

Throughput throughput_for(const SweepOptions& o, const Campaign& campaign, const CampaignLayout& layout, int threads) {
  if (o.throughput > 0) return {o.throughput, "given with --throughput"};
  const Throughput measured = measured_by_finished_cases(campaign, layout, threads);
  if (measured.particle_steps_per_second > 0) return measured;
  return calibrate_throughput(campaign.cases.front().scene, threads);
}

// --emit-slurm's folder, else --out, else results/<campaign file stem>.
std::string campaign_root(const SweepOptions& o) {
  if (!o.slurm_dir.empty()) return o.slurm_dir;
  if (!o.out.empty()) return o.out;
  return (fs::path("results") / fs::path(o.campaign_file).stem()).string();
}

// A folder that holds another campaign is never written into.
void refuse_another_campaign(const CampaignLayout& layout, const Campaign& campaign) {
  if (!fs::exists(layout.manifest_file())) return;
  const json previous = io::read_json_file(layout.manifest_file());
  if (previous.value("campaign", "") != campaign.spec.name)
    throw io::ConfigError(layout.root, "", "holds campaign '" + previous.value("campaign", "") + "', not '" +
                                               campaign.spec.name + "': use another --out");
}

// After Slurm tasks (or a sweep killed outright) the campaign manifest still says what the sweep
// last saw; the report brings it up to date from the states of the case folders.
void update_campaign_manifest(const Campaign& campaign, const CampaignLayout& layout,
                              const std::vector<CaseStatus>& statuses) {
  if (!fs::exists(layout.manifest_file())) return;
  json manifest = io::read_json_file(layout.manifest_file());
  if (!manifest.contains("cases") || manifest["cases"].size() != campaign.cases.size()) return;
  bool all_finished = true;
  for (std::size_t k = 0; k < campaign.cases.size(); ++k) {
    const CaseStatus& s = statuses[k];
    const std::string status = s.state == CaseState::finished    ? "finished"
                               : s.state == CaseState::failed    ? s.detail
                               : s.state == CaseState::resumable ? "interrupted"
                                                                 : "pending";
    manifest["cases"][k]["status"] = status;
    all_finished = all_finished && status == "finished";
  }
  if (all_finished) manifest["status"] = "finished";
  manifest["updated"] = utc_now();
  write_json(layout.manifest_file(), manifest);
}

// --report-only: campaign.json and report.md from the cases as they are.
int report_only(const Campaign& campaign, const CampaignLayout& layout, const std::vector<CaseStatus>& statuses) {
  if (!fs::exists(layout.root)) throw io::ConfigError(layout.root, "", "holds no campaign to report on");
  const json results = write_campaign_report(campaign, layout);
  update_campaign_manifest(campaign, layout, statuses);
  std::size_t finished = 0;
  for (const auto& c : results["cases"]) finished += c["status"] == "finished" ? 1 : 0;
  std::cout << "campaign report of " << finished << " finished case" << (finished == 1 ? "" : "s") << " of "
            << campaign.cases.size() << ": " << layout.root << "/report.md, " << layout.root << "/campaign.json\n";
  return 0;
}

// Cases at once: as asked, else one per core on one thread each, but no more than there are cases to
// run (a lone case takes every core). Cases side by side scale better than threads in one case: on
// this 2-core machine a campaign of two small Couette cells finished 1.38x sooner as 2 cases x 1
// thread than as 1 case x 2 threads (bench/README.md, "Campaign throughput").
int jobs_for(const SweepOptions& o, int cores, int cases_to_run) {
  if (o.jobs > 0) return o.jobs;
  const int per_case = o.threads > 0 ? o.threads : 1;
  return std::max(1, std::min(std::max(1, cores / per_case), cases_to_run));
}

// --emit-slurm: the manifest, the case files and a job array whose time limit fits the longest case.
int emit_slurm(const Campaign& campaign, const CampaignLayout& layout, json manifest, const CostEstimate& cost,
               const SweepOptions& o, int threads) {
  manifest["status"] = "emitted for Slurm";
  manifest["updated"] = utc_now();
  write_json(layout.manifest_file(), manifest);
  double longest = 0.0;
  for (const double s : cost.case_seconds) longest = std::max(longest, std::isfinite(s) ? s : 0.0);
  write_slurm_files(campaign, layout, {o.program, fs::absolute(o.campaign_file).lexically_normal().string(), threads, longest});
  std::cout << "Slurm job array written to " << layout.root << "/sweep.slurm; submit it with " << layout.root
            << "/submit.sh (the report follows with `sfrdem sweep " << o.campaign_file << " --out " << layout.root
            << " --report-only`)\n";
  return 0;
}

}  // namespace

int run_sweep(const SweepOptions& o) { return run_campaign(read_campaign_file(o.campaign_file), o); }

int run_campaign(const CampaignSpec& spec, const SweepOptions& o) {
  // Every input problem is found before anything is written.
  const Campaign campaign = expand_campaign(spec);
  const std::string root = campaign_root(o);
  const CampaignLayout layout{root};
  refuse_another_campaign(layout, campaign);
  const int cores = scenarios::usable_cores();

  // Taken before the cases' states are read, when the folder exists: a killed sweep's cases may still
  // be writing their last checkpoint or finishing (dry runs read without it: they write nothing).
  std::optional<SweepLock> lock;
  if (!o.dry_run && fs::is_directory(root)) lock.emplace(root);
  std::vector<CaseStatus> statuses;
  std::vector<std::string> states;
  std::vector<bool> to_run;
  std::vector<double> done;
  for (const auto& c : campaign.cases) {
    statuses.push_back(read_case_status(layout, c));
    const CaseStatus& s = statuses.back();
    states.push_back(state_name(s.state));
    if (s.state == CaseState::resumable && s.particle_steps_done > 0 && c.particle_steps > 0)
      states.back() += fmt::format(" ({:.0f} % done)", std::min(99.0, 100.0 * s.particle_steps_done / c.particle_steps));
    to_run.push_back(initial_status(s, o.retry_failed) == "pending");
    done.push_back(s.particle_steps_done);
  }
  const int jobs = jobs_for(o, cores, static_cast<int>(std::count(to_run.begin(), to_run.end(), true)));
  const int threads = o.threads > 0 ? o.threads : std::max(1, cores / jobs);

  if (o.report_only) return report_only(campaign, layout, statuses);

  const Throughput throughput = throughput_for(o, campaign, layout, threads);
  const CostEstimate cost = estimate_cost(campaign, to_run, throughput, o.slurm_dir.empty() ? jobs : 1 << 20, done);
  const std::string plan = describe_plan(campaign, states, cost, throughput, o.slurm_dir.empty() ? jobs : 0, threads);
  std::cout << plan;
  if (o.slurm_dir.empty() && jobs * threads > cores)
    spdlog::warn("sweep: {} cases at once with {} thread{} each is more than the {} cores this sweep may use: they will share "
                 "cores and run slower than estimated",
                 jobs, threads, threads == 1 ? "" : "s", cores);
  if (o.dry_run) {
    std::cout << "dry run: every case is valid; nothing was written (campaign folder would be " << root << ")\n";
    return 0;
  }

  fs::create_directories(root);
  if (!lock) lock.emplace(root);
  io::RunLog log(root);
  log.note(spdlog::level::info, "sweep " + o.campaign_file + " -> " + root + "\n" + plan);
  write_scenes(campaign, layout);
  json manifest = campaign_manifest(campaign, layout);
  manifest["estimate"] = {{"particle_steps", cost.particle_steps},
                          {"seconds", cost.seconds},
                          {"throughput", throughput.particle_steps_per_second},
                          {"throughput_measured", throughput.how},
                          {"jobs", jobs},
                          {"threads_per_case", threads}};
  for (std::size_t k = 0; k < campaign.cases.size(); ++k)
    manifest["cases"][k]["status"] = initial_status(statuses[k], o.retry_failed);

  if (!o.slurm_dir.empty()) return emit_slurm(campaign, layout, std::move(manifest), cost, o, threads);

  const int status = run_cases(campaign, layout, statuses, manifest, {o.program, jobs, threads, o.retry_failed});
  if (status != 130) {
    write_campaign_report(campaign, layout);
    spdlog::info("sweep: campaign report in {}/report.md and {}/campaign.json", root, root);
  }
  return status;
}

}  // namespace sfrdem::workflow::campaign
