#pragma once
// The particle files of a run, each at its own interval in simulated time: LAMMPS text dumps (OVITO),
// VTK for ParaView and OVITO, both plain or compressed, and compact binary snapshots with ids (for the
// displacement measurements).
#include "engine/simulation.hpp"
#include "io/vtk_file.hpp"

#include <memory>
#include <string>

namespace sfrdem::scenarios {

struct ParticleOutputSettings {
  double dump_every = 0.0;      // tau; 0 = none
  double vtk_every = 0.0;
  double snapshot_every = 0.0;
  double start = 0.0;           // no file before this time
  bool compress = false;        // dumps gzipped, VTK arrays zlib-compressed
};

class ParticleOutputs {
 public:
  ParticleOutputs(std::string output_dir, ParticleOutputSettings settings, Vec3 box_lo, Vec3 box_hi);
  // Writes whatever is due at the simulation's current time; call after every step.
  void write_due(const Simulation& simulation);
  // The time the next file is due at (infinite when none is written).
  double next_due() const;
  // Next due times are state: a resumed run must write the same files.
  void save(std::ostream& out) const;
  void load(std::istream& in);
  std::string snapshot_folder() const;

 private:
  bool due(double& next, double every, double time, double dt) const;
  std::string dir_;
  ParticleOutputSettings settings_;
  Vec3 lo_, hi_;
  double next_dump_, next_vtk_, next_snapshot_;
  std::unique_ptr<io::VtkSeries> vtk_;
};

}  // namespace sfrdem::scenarios
