// sfrdem run FILE.json [--out DIR] [--threads N] [--force]
#include "app/command.hpp"
#include "scenarios/scenario.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>

namespace sfrdem::app {
namespace {

struct RunArguments {
  std::string file;
  std::string out;
  int threads = 1;
  bool force = false;
};

void run_scene(const RunArguments& a) {
  namespace fs = std::filesystem;
  // Every input problem is found before anything is written.
  scenarios::LoadedScene scene = scenarios::load_scene_file(a.file);
  const std::string out = a.out.empty() ? (fs::path("results") / fs::path(a.file).stem()).string() : a.out;
  io::prepare_results_folder(out, io::FolderMode::fresh, a.force);
  scenarios::RunOptions options;
  options.output_dir = out;
  options.threads = a.threads;
  options.build = {SFRDEM_VERSION, SFRDEM_GIT_REVISION};
  options.input_file = a.file;
  io::Manifest manifest(out, options.build, a.file, scene.config.json());
  manifest.data()["threads"] = a.threads;
  manifest.write();
  spdlog::info("{} '{}' -> {}", scene.type->name, a.file, out);
  try {
    scene.scenario->run(options, manifest);
  } catch (const std::exception& e) {
    manifest.set_status(std::string("failed: ") + e.what());
    manifest.write();
    throw;
  }
  manifest.set_status("finished");
  manifest.write();
  std::cout << "results in " << out << "\n";
}

const CommandRegistration registration{"run", [](CLI::App& program) {
  auto args = std::make_shared<RunArguments>();
  auto* run = program.add_subcommand("run", "run one scene from a JSON file");
  run->add_option("file", args->file, "scene JSON file")->required()->check(CLI::ExistingFile);
  run->add_option("--out", args->out, "results folder (default results/<file stem>)");
  run->add_option("--threads", args->threads, "worker threads (results do not depend on it)")
      ->check(CLI::Range(1, 1024));
  run->add_flag("--force", args->force, "overwrite a results folder that holds earlier results");
  run->callback([args] { run_scene(*args); });
}};

}  // namespace
}  // namespace sfrdem::app
