#pragma once
// Particle files for ParaView and OVITO: one VTK XML PolyData file (.vtp) per frame, holding the
// centres as points (with one vertex cell each, so that they render without a filter) and the point
// data id, radius, group, velocity, angular_velocity and force; the frame time is stored as the
// field "TimeValue", which ParaView reads. A .pvd collection lists the frames with their times.
// Show spheres with the Point Gaussian representation (scale array "radius") or a Glyph filter.
// The arrays are text, or raw binary compressed with zlib in the file's appended section (VTK's
// vtkZLibDataCompressor, which ParaView and OVITO read): a third to a quarter of the size, and exact.
#include "engine/particle_store.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace sfrdem {
class Simulation;
}

namespace sfrdem::io {

enum class VtkEncoding { ascii, zlib };

// Written atomically. As text, numbers are written in the shortest form that reads back to the same
// double; compressed, they are the doubles' own bytes.
void write_vtk_particles(const std::string& path, const ParticleStore& particles, double time, std::uint64_t step,
                         VtkEncoding encoding = VtkEncoding::ascii);

// A time series of .vtp frames in one folder, listed by <folder>/<name>.pvd, which is rewritten
// atomically after each frame, so that ParaView can open the series while the run goes on.
class VtkSeries {
 public:
  struct Entry {
    double time = 0.0;
    std::string file;  // relative to the folder
  };

  // Creates the folder if needed. An existing collection of the same name is read back, so that a
  // resumed run extends it.
  explicit VtkSeries(std::string folder, VtkEncoding encoding = VtkEncoding::ascii, std::string name = "particles");

  // Writes <name>_<step, 9 digits>.vtp and rewrites the collection. Frames already listed at or after
  // this time (written before a restart by the steps now being redone) are dropped from the list.
  // Returns the frame file's path.
  std::string add(const ParticleStore& particles, double time, std::uint64_t step);
  std::string add(const Simulation& simulation);

  const std::vector<Entry>& entries() const { return entries_; }
  std::string collection_path() const;

 private:
  void read_collection();
  void write_collection() const;
  std::string folder_;
  std::string name_;
  VtkEncoding encoding_;
  std::vector<Entry> entries_;
};

}  // namespace sfrdem::io
