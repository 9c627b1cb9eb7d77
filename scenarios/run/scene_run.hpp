#pragma once
// The time loop of a scene: phases of stepping with progress, periodic checkpoints in simulated time,
// and a clean stop on SIGINT/SIGTERM. A checkpoint holds the engine's exact state and the scene's own
// (phase, clocks, random generators, accumulators), so a resumed run continues bit for bit.
#include "engine/simulation.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>

namespace sfrdem::scenarios {

class SceneRun {
 public:
  using SaveState = std::function<void(std::ostream&)>;
  using LoadState = std::function<void(std::istream&)>;

  // `inputs` (the scene's resolved configuration) are written into every checkpoint, and a checkpoint
  // is continued only under the same inputs.
  SceneRun(Simulation& simulation, std::string output_dir, nlohmann::json inputs, double checkpoint_every_tau,
           SaveState save_scene, double stop_at = INFINITY);

  // Steps until `finished()` holds (checked after each step) or the clock reaches t_end, calling
  // `each_step` after every step. Checkpoints every checkpoint_every_tau of simulated time; when a
  // stop was requested (a signal, or the clock reaching stop_at) it checkpoints and throws Interrupted.
  // `quiet_steps`, where given (and `finished` is not), says after how many steps from now `each_step`
  // may next act (it does nothing after the ones before): those steps run as one Simulation::run(),
  // which is faster and gives the same bits as stepping one by one.
  void advance(const std::string& phase, double t_end, const std::function<void()>& each_step,
               const std::function<bool()>& finished = {}, const std::function<std::uint64_t()>& quiet_steps = {});
  void checkpoint();
  // Called after each checkpoint is written: the scene records there how far its run has come
  // (run_progress), so that a campaign's plan prices a case it resumes at what is left.
  void after_each_checkpoint(std::function<void()> record) { after_checkpoint_ = std::move(record); }

  // For `quiet_steps`: the number q >= 1 of steps such that something due at time t_due (which acts
  // once the clock reaches t_due - dt/2, as every scene's schedule does) does not act before the q-th
  // step from now. A step of margin absorbs the rounding of the summed clock.
  static std::uint64_t steps_clear_of(const Simulation& simulation, double t_due);

  std::string checkpoint_path() const;
  static bool has_checkpoint(const std::string& output_dir);
  // Throws io::ConfigError naming the file when output_dir's checkpoint is missing, truncated, damaged
  // or of another format, or (given `inputs`) was written for other inputs, naming the keys that
  // differ: `--resume` calls it before it touches the results folder.
  static void check_checkpoint(const std::string& output_dir, const nlohmann::json* inputs = nullptr);
  // Restores the engine state and then the scene's (in that order) from output_dir's checkpoint;
  // io::ConfigError when the file is damaged or does not fit the scene.
  static void restore(const std::string& output_dir, Simulation& simulation, const LoadState& load_scene,
                      const nlohmann::json& inputs);

 private:
  Simulation& simulation_;
  std::string output_dir_;
  nlohmann::json inputs_;
  double checkpoint_every_;
  SaveState save_scene_;
  double next_checkpoint_;
  double stop_at_;
  std::function<void()> after_checkpoint_;
};

}  // namespace sfrdem::scenarios
