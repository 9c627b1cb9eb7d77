#include "scenarios/run/particle_outputs.hpp"

#include "io/atomic_file.hpp"
#include "io/gzip.hpp"
#include "io/lammps_files.hpp"
#include "io/snapshot_file.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <istream>
#include <ostream>
#include <sstream>

namespace sfrdem::scenarios {

namespace fs = std::filesystem;

ParticleOutputs::ParticleOutputs(std::string output_dir, ParticleOutputSettings settings, Vec3 box_lo, Vec3 box_hi)
    : dir_(std::move(output_dir)), settings_(settings), lo_(box_lo), hi_(box_hi) {
  next_dump_ = next_vtk_ = next_snapshot_ = settings_.start;
  if (settings_.dump_every > 0) fs::create_directories(fs::path(dir_) / "dump");
  if (settings_.snapshot_every > 0) fs::create_directories(snapshot_folder());
  if (settings_.vtk_every > 0)
    vtk_ = std::make_unique<io::VtkSeries>((fs::path(dir_) / "vtk").string(),
                                           settings_.compress ? io::VtkEncoding::zlib : io::VtkEncoding::ascii);
}

std::string ParticleOutputs::snapshot_folder() const { return (fs::path(dir_) / "snapshots").string(); }

bool ParticleOutputs::due(double& next, double every, double time, double dt) const {
  if (every <= 0 || time < next - 0.5 * dt) return false;
  next += every;
  return true;
}

void ParticleOutputs::write_due(const Simulation& s) {
  const double t = s.time(), dt = s.dt();
  const auto step = s.step_count();
  if (due(next_dump_, settings_.dump_every, t, dt)) {
    const auto name = (fs::path(dir_) / "dump" /
                       fmt::format("dump.{:09d}.lammpstrj{}", step, settings_.compress ? ".gz" : ""))
                          .string();
    const auto& b = s.boundaries();
    const io::DumpFrame frame{static_cast<long long>(step), lo_, hi_, {b.periodic(0), b.periodic(1), b.periodic(2)}};
    io::write_atomically(
        name,
        [&](std::ostream& o) {
          if (!settings_.compress) {
            io::write_lammps_dump(o, frame, s.particles());
          } else {
            std::ostringstream text;  // gzipped whole: a dump is at most tens of MB
            io::write_lammps_dump(text, frame, s.particles());
            o << io::gzip(text.str());
          }
        },
        /*binary=*/true);
  }
  if (due(next_vtk_, settings_.vtk_every, t, dt)) vtk_->add(s);
  if (due(next_snapshot_, settings_.snapshot_every, t, dt))
    io::write_snapshot((fs::path(snapshot_folder()) / fmt::format("snapshot.{:09d}.bin", step)).string(),
                       io::snapshot_of(s, /*with_velocities=*/false));
}

double ParticleOutputs::next_due() const {
  double next = INFINITY;
  if (settings_.dump_every > 0) next = std::min(next, next_dump_);
  if (settings_.vtk_every > 0) next = std::min(next, next_vtk_);
  if (settings_.snapshot_every > 0) next = std::min(next, next_snapshot_);
  return next;
}

void ParticleOutputs::save(std::ostream& out) const {
  const double next[3] = {next_dump_, next_vtk_, next_snapshot_};
  out.write(reinterpret_cast<const char*>(next), sizeof next);
}

void ParticleOutputs::load(std::istream& in) {
  double next[3];
  in.read(reinterpret_cast<char*>(next), sizeof next);
  if (!in) throw std::runtime_error("checkpoint is truncated (output schedule)");
  next_dump_ = next[0];
  next_vtk_ = next[1];
  next_snapshot_ = next[2];
}

}  // namespace sfrdem::scenarios
