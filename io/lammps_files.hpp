#pragma once
// Interchange with LAMMPS: read a data file (atom_style sphere: id type diameter density x y z) or a
// text dump as initial particles, and write text dumps that OVITO and LAMMPS tools read.
// Files ending in .gz are read through zlib.
#include "engine/particle_store.hpp"
#include "measure/profile_frame.hpp"

#include <array>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace sfrdem::io {

struct LammpsParticles {
  std::vector<ParticleState> particles;
  std::vector<int> type;  // LAMMPS atom type of each particle
  Vec3 box_lo = Vec3::Zero();
  Vec3 box_hi = Vec3::Zero();
  long long timestep = 0;
};

LammpsParticles read_lammps_data(const std::string& path);
// Reads the first frame; the columns are found from the ITEM: ATOMS header (id, x, y, z and either
// radius or diameter are required; type, vx.., omegax.. or wx.., mass or density are optional).
// Without a mass column, the mass is that of a sphere of density 6/pi (m = 1 for d = 1).
LammpsParticles read_lammps_dump(const std::string& path);

// Every frame of a text dump as a table: the ATOMS column names and one row of numbers per atom.
struct DumpTable {
  long long timestep = 0;
  Vec3 box_lo = Vec3::Zero(), box_hi = Vec3::Zero();
  std::array<bool, 3> periodic{false, false, false};  // from the BOX BOUNDS flags ("pp")
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const;  // -1 when absent
};
std::vector<DumpTable> read_lammps_dump_tables(const std::string& path, std::size_t max_frames = SIZE_MAX);

// A dump frame as the displacement method sees it: ids and positions at time timestep x dt, the
// periodic axes from the box. Throws std::runtime_error naming `path` without id, x, y and z columns.
PositionFrame position_frame_of(const DumpTable& table, double dt, const std::string& path);

struct DumpFrame {
  long long timestep;
  Vec3 box_lo, box_hi;
  std::array<bool, 3> periodic;
};

// ITEM: ATOMS id type x y z vx vy vz wx wy wz fx fy fz radius; type is 1 + the group code.
void write_lammps_dump(std::ostream& out, const DumpFrame& frame, const ParticleStore& particles);

}  // namespace sfrdem::io
