// sfrdem measure SCENE.json --frames PATH [--start TAU] [--out DIR]: measure frames from elsewhere (a
// folder of sfrdem snapshots or of LAMMPS text dumps, or one dump file) as the scene measures its own,
// so that another engine's run is measured like for like (dumps need id and x y z; times are timestep
// times the scene's time.dt).
#include "app/command.hpp"
#include "app/git_revision.hpp"
#include "app/recorded_outcome.hpp"
#include "io/config_error.hpp"
#include "io/results_folder.hpp"
#include "scenarios/scenario.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>

namespace sfrdem::app {
namespace {

namespace fs = std::filesystem;

struct MeasureArguments {
  std::string scene;
  std::string frames;
  std::string out;
  double start = 0.0;
  bool force = false;
};

void measure(const MeasureArguments& a) {
  nlohmann::json inputs = io::read_json_file(a.scene);
  inputs["measure"]["from"] = "snapshots";  // the frames are read from files, not captured
  inputs["measure"]["write_snapshots"] = true;
  scenarios::LoadedScene scene = scenarios::load_scene(inputs, a.scene);
  const std::string out = a.out.empty() ? (fs::path("results") / (fs::path(a.scene).stem().string() + "-measured")).string() : a.out;
  const auto lock = io::prepare_locked_results_folder(out, a.force);
  scenarios::RunOptions options;
  options.output_dir = out;
  options.build = {SFRDEM_VERSION, sfrdem::app::git_revision()};
  options.input_file = a.scene;
  io::Manifest manifest(out, options.build, a.scene, scene.config.json());
  manifest.data()["frames"] = a.frames;
  run_recording_outcome(manifest, scene.type->reporting, out,
                        fmt::format("{}: measuring the frames in {} -> {}", scene.type->name, a.frames, out),
                        [&] { scene.scenario->measure_frames(a.frames, a.start, options, manifest); });
}

const CommandRegistration registration{"measure", [](CLI::App& program) {
  auto args = std::make_shared<MeasureArguments>();
  auto* cmd = program.add_subcommand("measure", "measure frames from elsewhere (snapshots or LAMMPS dumps) as a scene measures its own");
  cmd->add_option("scene", args->scene, "scene JSON file: its measure.* and sfr.* keys and geometry say what to measure")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--frames", args->frames, "a folder of snapshot files or LAMMPS text dumps, or one dump file")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--start", args->start, "when the shear (or drain) began, tau: the window is counted from it");
  cmd->add_option("--out", args->out, "results folder (default results/<scene stem>-measured)");
  cmd->add_flag("--force", args->force, "overwrite a folder that holds earlier results");
  cmd->callback([args] { measure(*args); });
}};

}  // namespace
}  // namespace sfrdem::app
