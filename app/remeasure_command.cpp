// sfrdem remeasure RUN_DIR [--out DIR] [--set KEY=VALUE ...] [--force]: measure a finished run again
// from its snapshot files, with another window, other bins or other SFR settings, into a new folder.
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

struct RemeasureArguments {
  std::string run;
  std::string out;
  std::vector<std::string> settings;
  bool force = false;
};

// KEY=VALUE into the inputs; VALUE is JSON where it parses as JSON (200, [10, 30], true), else text.
void apply_setting(nlohmann::json& inputs, const std::string& setting) {
  const auto eq = setting.find('=');
  if (eq == std::string::npos || eq == 0) throw io::ConfigError("--set", setting, "must be KEY=VALUE");
  const std::string key = setting.substr(0, eq), text = setting.substr(eq + 1);
  // The particles' history is fixed by the run; only how it is measured and compared can change.
  if (key.rfind("measure.", 0) != 0 && key.rfind("sfr.", 0) != 0)
    throw io::ConfigError("--set", key, "only measure.* and sfr.* keys can change when a run is measured again");
  nlohmann::json value = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (value.is_discarded()) value = text;
  nlohmann::json* node = &inputs;
  std::size_t start = 0;
  for (std::size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1) node = &(*node)[key.substr(start, dot - start)];
  (*node)[key.substr(start)] = value;
}

void remeasure(const RemeasureArguments& a) {
  const std::string manifest_file = (fs::path(a.run) / "manifest.json").string();
  if (!fs::exists(manifest_file)) throw io::ConfigError(a.run, "", "holds no manifest.json: not a results folder");
  const nlohmann::json run_manifest = io::Manifest::read(a.run);
  if (run_manifest.value("status", "") != "finished")
    throw io::ConfigError(a.run, "", "holds no finished run (status: " + run_manifest.value("status", "none") + ")");
  if (const fs::path frames = fs::path(a.run) / "snapshots"; !fs::is_directory(frames) || fs::is_empty(frames))
    throw io::ConfigError(a.run, "measure.write_snapshots",
                          "the run kept no snapshots to measure again (it needed measure.write_snapshots: true)");
  nlohmann::json inputs = run_manifest.value("inputs", nlohmann::json::object());
  for (const auto& s : a.settings) apply_setting(inputs, s);
  inputs["measure"]["from"] = "snapshots";
  // Every input problem is found before anything is written.
  scenarios::LoadedScene scene = scenarios::load_scene(inputs, manifest_file);
  const std::string out = a.out.empty() ? (fs::path(a.run) / "remeasured").string() : a.out;
  if (fs::exists(out) && fs::equivalent(out, a.run))
    throw io::ConfigError("--out", out, "is the run's own folder: its results are never overwritten");
  const auto lock = io::prepare_locked_results_folder(out, a.force);
  scenarios::RunOptions options;
  options.output_dir = out;
  options.build = {SFRDEM_VERSION, sfrdem::app::git_revision()};
  options.input_file = manifest_file;
  io::Manifest manifest(out, options.build, manifest_file, scene.config.json());
  manifest.data()["remeasure_settings"] = a.settings;
  run_recording_outcome(manifest, scene.type->reporting, out,
                        fmt::format("{}: measuring {} again -> {}", scene.type->name, a.run, out),
                        [&] { scene.scenario->remeasure(a.run, run_manifest, options, manifest); });
}

const CommandRegistration registration{"remeasure", [](CLI::App& program) {
  auto args = std::make_shared<RemeasureArguments>();
  auto* cmd = program.add_subcommand("remeasure", "measure a finished run again from its snapshots (another window, bins or SFR settings)");
  cmd->add_option("run", args->run, "results folder of a finished run that kept its snapshots")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--out", args->out, "where the new results go (default RUN/remeasured)");
  cmd->add_option("--set", args->settings, "KEY=VALUE for a measure.* or sfr.* key, e.g. measure.window_start=200 (repeatable)");
  cmd->add_flag("--force", args->force, "overwrite a folder that holds earlier results");
  cmd->callback([args] { remeasure(*args); });
}};

}  // namespace
}  // namespace sfrdem::app
