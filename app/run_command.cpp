// sfrdem run FILE.json [--out DIR] [--threads N] [--force]
#include "app/command.hpp"
#include "app/git_revision.hpp"
#include "app/recorded_outcome.hpp"
#include "io/atomic_file.hpp"
#include "io/folder_lock.hpp"
#include "io/json_path.hpp"
#include "scenarios/run/scene_run.hpp"
#include "scenarios/scenario.hpp"
#include "scenarios/usable_cores.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>
#include <memory>

namespace sfrdem::app {
namespace {

struct RunArguments {
  std::string file;
  std::string out;
  std::string resume;
  double stop_at = INFINITY;
  int threads = scenarios::usable_cores();
  bool force = false;
};

void run_scene(const RunArguments& a) {
  namespace fs = std::filesystem;
  // Every input problem is found before anything is written.
  scenarios::LoadedScene scene = scenarios::load_scene_file(a.file);
  scene.scenario->check_input_files();
  const bool resume = !a.resume.empty();
  const std::string out =
      resume ? a.resume : (a.out.empty() ? (fs::path("results") / fs::path(a.file).stem()).string() : a.out);
  // Held until the run ends: no second run writes into this folder meanwhile.
  std::unique_ptr<io::FolderLock> lock;
  if (resume) {
    io::prepare_results_folder(out, io::FolderMode::resume, false);
    lock = std::make_unique<io::FolderLock>(out);
    const auto previous = io::Manifest::read(out);
    if (previous.value("status", "") == "finished")
      throw io::ConfigError(out, "", "holds a finished run: nothing to resume");
    if (const auto keys = io::differing_paths_text(
            scenarios::recorded_inputs_as_read_now(previous.value("inputs", nlohmann::json())), scene.config.json());
        !keys.empty())
      throw io::ConfigError(a.file, "", "its inputs differ from those of the run in " + out + " (at " + keys +
                                            "): cannot resume it");
    if (!scenarios::SceneRun::has_checkpoint(out))
      throw io::ConfigError(out, "", "has no checkpoint.bin to resume from");
    scenarios::SceneRun::check_checkpoint(out, &scene.config.json());
    if (const std::size_t stale = io::remove_stale_temporaries(out))
      spdlog::info("{}: removed {} partial file{} left by the interrupted run", out, stale, stale == 1 ? "" : "s");
  } else {
    lock = io::prepare_locked_results_folder(out, a.force);
  }
  scenarios::RunOptions options;
  options.output_dir = out;
  options.threads = a.threads;
  options.resume = resume;
  options.stop_at = a.stop_at;
  options.build = {SFRDEM_VERSION, sfrdem::app::git_revision()};
  options.input_file = a.file;
  io::Manifest manifest(out, options.build, a.file, scene.config.json());
  if (resume) {
    // Keep the first start; list every resumption (its time is this manifest's start).
    const auto previous = io::Manifest::read(out);
    nlohmann::json resumed = previous.value("resumed", nlohmann::json::array());
    resumed.push_back(manifest.data()["started"]);
    manifest.data()["resumed"] = resumed;
    manifest.data()["started"] = previous.value("started", "");
    // How far the checkpoint it resumes from had come, until its next checkpoint says more.
    if (previous.contains("progress")) manifest.data()["progress"] = previous["progress"];
  }
  manifest.data()["threads"] = a.threads;
  manifest.write();
  const std::string starting =
      fmt::format("{} '{}' -> {}{} on {} thread{}", scene.type->name, a.file, out, resume ? " (resuming)" : "",
                  a.threads, a.threads == 1 ? "" : "s");
  run_recording_outcome(manifest, scene.type->reporting, out, starting, [&] { scene.scenario->run(options, manifest); });
}

const CommandRegistration registration{"run", [](CLI::App& program) {
  auto args = std::make_shared<RunArguments>();
  auto* run = program.add_subcommand("run", "run one scene from a JSON file");
  run->add_option("file", args->file, "scene JSON file")->required()->check(CLI::ExistingFile);
  run->add_option("--out", args->out, "results folder (default results/<file stem>)");
  run->add_option("--threads", args->threads, "worker threads (default: the cores this process may use; results do not depend on it)")
      ->check(CLI::Range(1, 1024));
  run->add_flag("--force", args->force, "overwrite a results folder that holds earlier results");
  run->add_option("--resume", args->resume, "continue the interrupted run in this results folder from its checkpoint")
      ->excludes("--out")
      ->excludes("--force");
  run->add_option("--stop-at", args->stop_at,
                  "stop at this simulated time (tau) with a checkpoint, to be continued with --resume")
      ->check(CLI::PositiveNumber);
  run->callback([args] { run_scene(*args); });
}};

}  // namespace
}  // namespace sfrdem::app
