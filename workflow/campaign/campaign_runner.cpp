#include "workflow/campaign/campaign_runner.hpp"

#include "io/results_folder.hpp"
#include "workflow/campaign/campaign_cost.hpp"
#include "workflow/campaign/campaign_results.hpp"
#include "workflow/campaign/case_naming.hpp"
#include "workflow/campaign/case_processes.hpp"
#include "scenarios/run/interrupt.hpp"
#include "scenarios/scene_reporting.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <map>

namespace sfrdem::workflow::campaign {

namespace fs = std::filesystem;
using nlohmann::json;

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buffer;
}

std::string initial_status(const CaseStatus& status, bool retry_failed) {
  if (status.state == CaseState::finished) return "finished";
  if (status.state == CaseState::failed && !retry_failed)
    return status.detail + " (not retried: run the sweep with --retry-failed to run it again)";
  return "pending";
}

namespace {

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

class Runner {
 public:
  Runner(const Campaign& campaign, const CampaignLayout& layout, const std::vector<CaseStatus>& statuses,
         json& manifest, const RunnerSettings& settings)
      : campaign_(campaign), layout_(layout), start_states_(statuses), manifest_(manifest), settings_(settings) {
    for (std::size_t k = 0; k < campaign.cases.size(); ++k) {
      index_[campaign.cases[k].id] = k;
      status_.push_back(initial_status(statuses[k], settings.retry_failed));
    }
  }

  int run() {
    scenarios::InterruptGuard guard;
    fs::create_directories(fs::path(layout_.root) / "logs");
    to_finish_ = 0;
    for (const auto& s : status_) to_finish_ += s == "pending" ? 1 : 0;
    write_manifest("running");
    bool stopping = false;
    while (true) {
      block_orphans();
      if (scenarios::InterruptGuard::requested()) {
        scenarios::InterruptGuard::clear();
        if (!stopping)
          spdlog::warn("sweep: stopping: {} running case{} will checkpoint; nothing new starts", processes_.running(),
                       processes_.running() == 1 ? "" : "s");
        processes_.signal_all(SIGINT);
        stopping = true;
      }
      if (!stopping) launch_ready();
      if (processes_.running() == 0) break;
      if (const auto ended = processes_.wait(0.2)) on_end(*ended);
    }
    return finish(stopping);
  }

 private:
  void write_manifest(const std::string& status) {
    manifest_["status"] = status;
    manifest_["updated"] = utc_now();
    for (std::size_t k = 0; k < status_.size(); ++k) manifest_["cases"][k]["status"] = status_[k];
    write_json(layout_.manifest_file(), manifest_);
  }

  // A case whose packing comes from a case that failed cannot run.
  void block_orphans() {
    for (std::size_t k = 0; k < status_.size(); ++k) {
      const std::string& from = campaign_.cases[k].packing_from;
      if (status_[k] != "pending" || from.empty()) continue;
      const std::string& maker = status_[index_[from]];
      if (starts_with(maker, "failed") || starts_with(maker, "blocked")) {
        status_[k] = "blocked: case " + from + ", which makes its packing, did not finish";
        spdlog::error("sweep: case {} cannot run: {}", campaign_.cases[k].id, status_[k]);
        write_manifest("running");
      }
    }
  }

  void launch_ready() {
    for (std::size_t k = 0; k < status_.size() && processes_.running() < static_cast<std::size_t>(settings_.jobs); ++k) {
      const CampaignCase& c = campaign_.cases[k];
      if (status_[k] != "pending") continue;
      if (!c.packing_from.empty() && status_[index_[c.packing_from]] != "finished") continue;
      if (!c.packing_from.empty() && !fs::exists(fs::path(layout_.case_dir(c.packing_from)) / "packing.dump")) {
        status_[k] = "failed: " + layout_.case_dir(c.packing_from) + "/packing.dump, its packing, is missing";
        spdlog::error("sweep: case {} {}", c.id, status_[k]);
        write_manifest("running");
        continue;
      }
      launch(k);
    }
  }

  void launch(std::size_t k) {
    const CampaignCase& c = campaign_.cases[k];
    const std::string dir = layout_.case_dir(c.id);
    std::vector<std::string> args{"run", layout_.scene_file(c.id)};
    std::string how;
    switch (start_states_[k].state) {
      case CaseState::resumable:
        args.insert(args.end(), {"--resume", dir});
        how = " (resuming from its checkpoint)";
        break;
      case CaseState::not_started:
        args.insert(args.end(), {"--out", dir});
        break;
      default:  // something there and nothing to continue from, or a failed case run again
        args.insert(args.end(), {"--out", dir, "--force"});
        how = " (starting again)";
    }
    args.insert(args.end(), {"--threads", std::to_string(settings_.threads)});
    const std::string parameters = describe_settings(c.settings);
    spdlog::info("sweep: starting case {}{}{}{}, {} thread{}; log {}", c.id, parameters.empty() ? "" : " (" + parameters + ")",
                 c.packing_from.empty() ? "" : " from the packing of " + c.packing_from, how, settings_.threads,
                 settings_.threads == 1 ? "" : "s", layout_.log_file(c.id));
    processes_.start(c.id, settings_.program, args, layout_.log_file(c.id));
    status_[k] = "running";
    write_manifest("running");
  }

  std::string case_manifest_status(const std::string& id) {
    try {
      return io::Manifest::read(layout_.case_dir(id)).value("status", "");
    } catch (const std::exception&) {
      return "";
    }
  }

  void on_end(const EndedCase& ended) {
    const std::size_t k = index_[ended.id];
    const std::string log = layout_.log_file(ended.id);
    if (ended.exit_code == 0) {
      status_[k] = "finished";
      ++finished_;
      std::string result;
      try {
        result = headline(*campaign_.type, scenarios::run_metrics(campaign_.type->reporting, io::Manifest::read(layout_.case_dir(ended.id))));
      } catch (const std::exception& e) {
        result = std::string("(results unreadable: ") + e.what() + ")";
      }
      spdlog::info("sweep: [{}/{}] case {} finished in {}: {}", finished_, to_finish_, ended.id,
                   scenarios::human_duration(ended.seconds), result);
    } else if (ended.exit_code == 130) {
      status_[k] = "interrupted";
      spdlog::warn("sweep: case {} stopped with a checkpoint after {}", ended.id, scenarios::human_duration(ended.seconds));
    } else if (ended.exit_code == 3) {
      const std::string reason = case_manifest_status(ended.id);  // "failed: physics failure at ..."
      status_[k] = starts_with(reason, "failed") ? reason : "failed: physics failure (see " + log + ")";
      spdlog::error("sweep: case {} failed (physics failure; see {}): {}", ended.id, log, status_[k]);
    } else if (ended.exit_code >= 0) {
      status_[k] = "failed: sfrdem run exited with status " + std::to_string(ended.exit_code) + " (see " + log + ")";
      spdlog::error("sweep: case {} {}", ended.id, status_[k]);
    } else {
      status_[k] = "killed by signal " + std::to_string(ended.signal) + " (run the sweep again to continue it)";
      spdlog::error("sweep: case {} was {}", ended.id, status_[k]);
    }
    write_manifest("running");
  }

  int finish(bool stopping) {
    std::size_t failed = 0, open = 0;
    for (const auto& s : status_) {
      failed += starts_with(s, "failed") || starts_with(s, "blocked") || starts_with(s, "killed") ? 1 : 0;
      open += s == "pending" || s == "interrupted" || s == "running" ? 1 : 0;
    }
    if (stopping || open > 0) {
      write_manifest("interrupted: run the same sweep command again to continue");
      spdlog::warn("sweep: interrupted with {} case{} unfinished; run the same command again to continue", open,
                   open == 1 ? "" : "s");
      return 130;
    }
    write_manifest(failed ? "failed: " + std::to_string(failed) + " case" + (failed == 1 ? "" : "s") + " did not finish"
                          : "finished");
    return failed ? 3 : 0;
  }

  const Campaign& campaign_;
  const CampaignLayout& layout_;
  const std::vector<CaseStatus>& start_states_;
  json& manifest_;
  RunnerSettings settings_;
  std::map<std::string, std::size_t> index_;
  std::vector<std::string> status_;
  CaseProcesses processes_;
  std::size_t finished_ = 0, to_finish_ = 0;
};

}  // namespace

int run_cases(const Campaign& campaign, const CampaignLayout& layout, const std::vector<CaseStatus>& statuses,
              json& manifest, const RunnerSettings& settings) {
  return Runner(campaign, layout, statuses, manifest, settings).run();
}

}  // namespace sfrdem::workflow::campaign
