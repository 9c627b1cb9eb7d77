#include "scenarios/run/scene_run.hpp"

#include "io/config_error.hpp"
#include "io/framed_file.hpp"
#include "io/json_path.hpp"
#include "measure/profile_serialization.hpp"
#include "scenarios/progress.hpp"
#include "scenarios/run/interrupt.hpp"
#include "scenarios/scenario.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace sfrdem::scenarios {

namespace {
// Version 1: the framed file (tag, version, length, payload, CRC-32) of io/framed_file.hpp.
constexpr io::FrameKind kCheckpoint{"SFRDEMCK", 1, "checkpoint"};

std::string checkpoint_file(const std::string& output_dir) {
  return (std::filesystem::path(output_dir) / "checkpoint.bin").string();
}
}  // namespace

SceneRun::SceneRun(Simulation& simulation, std::string output_dir, nlohmann::json inputs, double checkpoint_every_tau,
                   SaveState save_scene, double stop_at)
    : simulation_(simulation),
      output_dir_(std::move(output_dir)),
      inputs_(std::move(inputs)),
      checkpoint_every_(checkpoint_every_tau),
      save_scene_(std::move(save_scene)),
      stop_at_(stop_at) {
  next_checkpoint_ = checkpoint_every_ > 0 ? (std::floor(simulation_.time() / checkpoint_every_) + 1) * checkpoint_every_
                                           : INFINITY;
}

std::string SceneRun::checkpoint_path() const { return checkpoint_file(output_dir_); }

bool SceneRun::has_checkpoint(const std::string& output_dir) {
  return std::filesystem::exists(checkpoint_file(output_dir));
}

void SceneRun::checkpoint() {
  // The inputs first, so that a checkpoint is never continued under other ones.
  std::ostringstream payload;
  const std::string inputs = inputs_.dump();
  binary::put_u64(payload, inputs.size());
  payload << inputs;
  simulation_.save_state(payload);
  save_scene_(payload);
  if (!payload) throw std::runtime_error(checkpoint_path() + ": could not assemble the checkpoint");
  io::write_framed(checkpoint_path(), kCheckpoint, std::move(payload).str());
  if (after_checkpoint_) after_checkpoint_();
}

namespace {
// The checkpoint's state, positioned after its inputs, once they are found equal to `inputs`.
std::istringstream open_checkpoint(const std::string& path, const nlohmann::json* inputs) {
  std::string payload = io::read_framed(path, kCheckpoint);
  const std::size_t size = payload.size();
  std::istringstream in(std::move(payload));
  nlohmann::json written;
  try {
    const std::uint64_t length = binary::Reader(in, path).u64();
    if (length > size) throw std::runtime_error("its inputs' length exceeds the file");
    std::string text(static_cast<std::size_t>(length), '\0');
    in.read(text.data(), static_cast<std::streamsize>(length));
    written = recorded_inputs_as_read_now(nlohmann::json::parse(text));
  } catch (const std::exception& e) {
    throw io::ConfigError(path, "", std::string("does not hold the inputs it was written for: ") + e.what());
  }
  if (inputs && written != *inputs)
    throw io::ConfigError(path, "", "was written for other inputs (they differ at " +
                                        io::differing_paths_text(written, *inputs) + ")");
  return in;
}
}  // namespace

void SceneRun::check_checkpoint(const std::string& output_dir, const nlohmann::json* inputs) {
  open_checkpoint(checkpoint_file(output_dir), inputs);
}

void SceneRun::restore(const std::string& output_dir, Simulation& simulation, const LoadState& load_scene,
                       const nlohmann::json& inputs) {
  const std::string path = checkpoint_file(output_dir);
  std::istringstream in = open_checkpoint(path, &inputs);
  try {
    simulation.load_state(in);
    load_scene(in);
  } catch (const std::exception& e) {
    // A whole file whose contents do not fit this scene: written by another build or another scene.
    throw io::ConfigError(path, "", std::string("does not fit this scene: ") + e.what());
  }
  if (in.peek() != std::char_traits<char>::eof())
    throw io::ConfigError(path, "", "does not fit this scene: bytes are left over after its state");
}

std::uint64_t SceneRun::steps_clear_of(const Simulation& simulation, double t_due) {
  const double steps = std::floor((t_due - 0.5 * simulation.dt() - simulation.time()) / simulation.dt());
  if (!(steps >= 1.0)) return 1;  // due now, or NaN
  return steps < 1e18 ? static_cast<std::uint64_t>(steps) : std::uint64_t{1} << 60;
}

void SceneRun::advance(const std::string& phase, double t_end, const std::function<void()>& each_step,
                       const std::function<bool()>& finished, const std::function<std::uint64_t()>& quiet_steps) {
  const double t_start = simulation_.time();
  // Half a step of tolerance: the clock is a sum of steps and must not miss an end time by rounding.
  const double eps = 0.5 * simulation_.dt();
  // At most this many steps between the progress reports and the checks for a stop request.
  constexpr std::uint64_t kMaxRun = 100;
  Progress progress(phase, t_end - t_start);
  while (simulation_.time() < t_end - eps && !(finished && finished())) {
    std::uint64_t steps = 1;
    if (quiet_steps && !finished)
      steps = std::min({quiet_steps(), kMaxRun, steps_clear_of(simulation_, t_end), steps_clear_of(simulation_, stop_at_),
                        steps_clear_of(simulation_, next_checkpoint_)});
    simulation_.run(std::max<std::uint64_t>(steps, 1));
    if (each_step) each_step();
    progress.update(simulation_.time() - t_start, simulation_.statistics().particle_steps);
    if (InterruptGuard::requested() || simulation_.time() >= stop_at_ - eps) {
      checkpoint();
      spdlog::warn("{}: interrupted at t = {:.3f} tau; checkpoint written, continue with --resume {}", phase,
                   simulation_.time(), output_dir_);
      throw Interrupted("interrupted at t = " + std::to_string(simulation_.time()) + " tau");
    }
    if (simulation_.time() >= next_checkpoint_ - eps) {
      checkpoint();
      next_checkpoint_ += checkpoint_every_;
    }
  }
  progress.finish(simulation_.time() - t_start, simulation_.statistics().particle_steps);
}

}  // namespace sfrdem::scenarios
