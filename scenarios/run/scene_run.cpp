#include "scenarios/run/scene_run.hpp"

#include "io/atomic_file.hpp"
#include "scenarios/progress.hpp"
#include "scenarios/run/interrupt.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace sfrdem::scenarios {

namespace {
constexpr char kMagic[8] = {'S', 'F', 'R', 'D', 'E', 'M', 'C', 'K'};
}

SceneRun::SceneRun(Simulation& simulation, std::string output_dir, double checkpoint_every_tau, SaveState save_scene,
                   double stop_at)
    : simulation_(simulation),
      output_dir_(std::move(output_dir)),
      checkpoint_every_(checkpoint_every_tau),
      save_scene_(std::move(save_scene)),
      stop_at_(stop_at) {
  next_checkpoint_ = checkpoint_every_ > 0 ? (std::floor(simulation_.time() / checkpoint_every_) + 1) * checkpoint_every_
                                           : INFINITY;
}

std::string SceneRun::checkpoint_path() const { return (std::filesystem::path(output_dir_) / "checkpoint.bin").string(); }

bool SceneRun::has_checkpoint(const std::string& output_dir) {
  return std::filesystem::exists(std::filesystem::path(output_dir) / "checkpoint.bin");
}

void SceneRun::checkpoint() {
  io::write_atomically(
      checkpoint_path(),
      [&](std::ostream& out) {
        out.write(kMagic, sizeof kMagic);
        simulation_.save_state(out);
        save_scene_(out);
      },
      /*binary=*/true);
}

void SceneRun::restore(const std::string& output_dir, Simulation& simulation, const LoadState& load_scene) {
  const std::string path = (std::filesystem::path(output_dir) / "checkpoint.bin").string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the checkpoint");
  char magic[sizeof kMagic];
  in.read(magic, sizeof magic);
  if (!in || !std::equal(magic, magic + sizeof magic, kMagic)) throw std::runtime_error(path + ": not an sfrdem checkpoint");
  try {
    simulation.load_state(in);
    load_scene(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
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
