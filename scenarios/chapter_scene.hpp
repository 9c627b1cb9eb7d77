#pragma once
// What the chapter's two scenes share: a packing made by pouring (as the thesis), by the fast
// generator, or read from a file, and settled; then the scene's own phases; thermo output, particle
// files, checkpoints and resume. A scene supplies its geometry and its phases through the hooks.
#include "engine/simulation.hpp"
#include "measure/profile_frame.hpp"
#include "io/growing_csv.hpp"
#include "io/lammps_files.hpp"
#include "scenarios/packing/packing_stats.hpp"
#include "scenarios/packing/pour.hpp"
#include "scenarios/run/particle_outputs.hpp"
#include "scenarios/run/scene_run.hpp"
#include "scenarios/scenario.hpp"

#include <functional>
#include <memory>
#include <optional>

namespace sfrdem::scenarios {

class ChapterScene : public Scenario {
 public:
  void run(const RunOptions& options, io::Manifest& manifest) override;
  void remeasure(const std::string& run_dir, const nlohmann::json& run_manifest, const RunOptions& options,
                 io::Manifest& manifest) override;
  void measure_frames(const std::string& frames, double start, const RunOptions& options, io::Manifest& manifest) override;
  void check_input_files() const override;
  PlannedParticles planned_particles() const override {
    return {static_cast<double>(particle_count()), "particles.count"};
  }

 protected:
  explicit ChapterScene(io::Config config, std::string name);

  // The scene's geometry: walls (added before initialise), boundaries, driven motion.
  virtual void build(Simulation& simulation) = 0;
  // packing.file's particles (packing.method "file"); io::ConfigError when it cannot be read.
  io::LammpsParticles read_packing_file() const;
  // Where the packing goes: the generator fills it, the pour inserts at its top.
  virtual FillRegion fill_region() const = 0;
  virtual std::uint64_t particle_count() const = 0;
  // Particles poured per tau (packing.pour.rate unless the scene scales it to the region it fills).
  virtual double pour_rate() const { return config_.number("packing.pour.rate"); }
  // Called once, when the packing has settled (before the scene's own phases).
  virtual void on_packing_settled(Simulation&) {}
  // The scene's phases after the packing; `run` can checkpoint and is interrupted through it.
  virtual void run_scene_phases(Simulation& simulation, SceneRun& run) = 0;
  virtual void save_scene_state(std::ostream& out) const = 0;
  virtual void load_scene_state(std::istream& in) = 0;
  virtual void write_results(const std::string& dir, nlohmann::json& results) = 0;
  // What write_results needs of the run that the frames do not hold, from its manifest's results (and
  // its folder; empty for frames from elsewhere).
  virtual void restore_for_remeasure(const std::string& run_dir, const nlohmann::json& results) = 0;
  // The frames of the shear or drain in time order: this run's snapshot files, those of the run being
  // measured again, or LAMMPS text dumps (time = timestep x time.dt; a file may hold several frames).
  void for_each_frame(const std::function<void(PositionFrame)>& use) const;
  // The rotational periodicity of the scene's frames (0: none), which a dump from another program
  // does not record: a wedge's remap is then undone as for the scene's own snapshots.
  virtual double wedge_angle() const { return 0.0; }
  // Box for dumps (LAMMPS needs one).
  virtual std::pair<Vec3, Vec3> dump_box() const = 0;

  // For the scene's phases: after every step, record thermo and write particle files that are due.
  void after_step(const Simulation& simulation);
  // After how many steps from now after_step may next act (SceneRun::advance's quiet_steps).
  std::uint64_t quiet_steps(const Simulation& simulation) const;
  const io::Config& config() const { return config_; }
  const std::string& name() const { return name_; }
  const std::string& output_dir() const { return output_dir_; }
  int phase() const { return phase_; }
  void set_phase(int phase) { phase_ = phase; }
  double settled_time() const { return settled_time_; }
  const PackingStats& packing() const { return packing_stats_; }

  static constexpr int kFill = 0, kSettle = 1, kFirstScenePhase = 2;

 private:
  void make_packing(Simulation& simulation, SceneRun& run);
  PourSettings pour_settings() const;
  void save_state(std::ostream& out) const;
  void load_state(std::istream& in);
  // The checkpointed fields of the packing phases, listed once for save_state and load_state
  // (scenarios/state_fields.hpp); Self is a const ChapterScene or a ChapterScene.
  template <class Fields, class Self>
  static void state_fields(Fields& f, Self& s);
  void record_thermo(const Simulation& simulation);

  io::Config config_;
  std::string name_;
  std::string output_dir_;
  std::string frames_;  // output_dir_/snapshots, the measured run's, or frames from elsewhere
  void measure_again(const std::string& run_dir, nlohmann::json results, io::Manifest& manifest);
  int phase_ = kFill;
  std::unique_ptr<Pourer> pourer_;
  double settle_until_ = 0.0;  // pour: end of the settle; generate and file: end of the free fall
  double settled_time_ = 0.0;
  PackingStats packing_stats_;
  double next_thermo_ = 0.0;
  io::GrowingCsv thermo_{{"time", "particles", "kinetic_energy_per_particle", "touching_pairs", "max_overlap",
                        "removed", "rebuilds"}};  // thermo.csv, growing
  std::unique_ptr<ParticleOutputs> outputs_;
};

}  // namespace sfrdem::scenarios
