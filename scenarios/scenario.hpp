#pragma once
// A scenario is a scene the user names in JSON ("scenario": "box"). Each registers itself from its
// own file with one ScenarioRegistration, giving its name, a one-line description, its schema (every
// key with default, unit, range and documentation) and a factory; no central list names them.
#include "io/config.hpp"
#include "io/results_folder.hpp"
#include "io/schema.hpp"
#include "scenarios/scene_reporting.hpp"

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sfrdem::scenarios {

struct RunOptions {
  std::string output_dir;
  int threads = 1;
  bool resume = false;
  // Stop at this simulated time with a checkpoint, as if interrupted (to split a long run).
  double stop_at = INFINITY;
  io::BuildInfo build;
  std::string input_file;
};

class Scenario {
 public:
  virtual ~Scenario() = default;
  // Reads the files the scene's input names (a packing, a LAMMPS data file) and throws io::ConfigError
  // for one that is missing or damaged. `sfrdem run` calls it before it makes the results folder; a
  // campaign's validation does not, since a shared packing is written by an earlier case.
  virtual void check_input_files() const {}
  // The particles the scene will hold at most, and the key that sets them, for the resource check
  // of load_scene (scenarios/resource_check.hpp); a count of 0 where the scene cannot say up front.
  struct PlannedParticles {
    double count = 0;
    std::string key;
  };
  virtual PlannedParticles planned_particles() const { return {}; }
  // Runs the scene, writing everything into options.output_dir (prepared by the caller).
  virtual void run(const RunOptions& options, io::Manifest& manifest) = 0;
  // Measures the finished run in `run_dir` (its manifest: `run_manifest`) again from its snapshot
  // files, as this scene's configuration says, and writes the results into options.output_dir
  // (prepared by the caller); the run's own files are only read. Throws std::runtime_error for a scene
  // that keeps no snapshots.
  virtual void remeasure(const std::string& run_dir, const nlohmann::json& run_manifest, const RunOptions& options,
                         io::Manifest& manifest);
  // Measures frames from elsewhere (a folder of snapshots or of LAMMPS text dumps, or one dump file),
  // whose shear or drain began at `start` tau, as this scene's configuration says.
  virtual void measure_frames(const std::string& frames, double start, const RunOptions& options, io::Manifest& manifest);
};

struct ScenarioType {
  std::string name;
  std::string description;
  std::function<io::Schema()> schema;  // without the "scenario" key itself
  std::function<std::unique_ptr<Scenario>(const io::Config&)> make;
  // Particle-steps the whole run will take (for cost estimates of campaigns), from the configuration.
  std::function<double(const io::Config&)> estimate_particle_steps;
  // Key prefixes read only after the packing is made: cases differing only there share a packing.
  std::vector<std::string> post_packing_keys;
  // Keys that shape a poured packing only; a case that takes a shared packing from a file sets them
  // to null (they would be refused beside packing.method "file").
  std::vector<std::string> pour_only_keys = {};
  // What its finished runs tell campaigns and studies.
  SceneReporting reporting = {};
};

class ScenarioRegistry {
 public:
  static void add(ScenarioType type);
  static const ScenarioType* find(const std::string& name);
  static std::vector<const ScenarioType*> all();  // sorted by name
};

struct ScenarioRegistration {
  explicit ScenarioRegistration(ScenarioType type) { ScenarioRegistry::add(std::move(type)); }
};

// A scene read from JSON: its type, its validated configuration (defaults resolved, "scenario"
// included) and the scenario object. Throws io::ConfigError for any bad input.
struct LoadedScene {
  const ScenarioType* type = nullptr;
  io::Config config{nlohmann::json::object(), ""};
  std::unique_ptr<Scenario> scenario;
};
LoadedScene load_scene(const nlohmann::json& input, const std::string& file);
LoadedScene load_scene_file(const std::string& file);

// The inputs a run recorded (complete, as the build that wrote them knew its keys), resolved as this
// build resolves a scene: a key added since takes its default. A run started by an older build so
// compares equal to the same scene now unless a key it ran with has another value or is no longer
// known; a key added since must default to what older builds did. Inputs this build cannot resolve
// (a key removed since, another scene) come back unchanged, and so compare unequal.
nlohmann::json recorded_inputs_as_read_now(const nlohmann::json& recorded);

}  // namespace sfrdem::scenarios
