#pragma once
// Snapshot files: one frame of the particles in a compact, versioned, little-endian binary format,
// for the displacement measurement of the velocity profiles (docs/physics/dem.md §4.4, §5.4) and for
// post-processing. Checkpoints (Simulation::save_state) hold far more; a snapshot holds what
// the measurement needs, and optionally velocities.
//
// Format version 2 (all integers unsigned, little-endian; doubles as IEEE-754 binary64):
//   char[8]  "SFRDEMSN"
//   u32      format version (2)
//   u32      flags: bit 0 set when velocities are stored
//   u64      step
//   f64      time (tau)
//   u32      periodic axes: bit a set when axis a (x, y, z) is periodic
//   f64[3]   box lo, f64[3] box hi (the periodic lengths are hi - lo)
//   f64      wedge angle (radians, 0 when there is no wedge); f64[3] wedge centre (x, y used)
//   u64      particle count n
//   n times  u64 id, f64[3] position, f64 radius, [f64[3] velocity if flagged], u8 group (0 mobile,
//            1 frozen, 2 driven)
//   u32      CRC-32 (zlib) of every byte before it
// Version 1, which earlier builds wrote and this one still reads, is the same without the radius.
#include "engine/particle_store.hpp"
#include "measure/profile_frame.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace sfrdem {
class Simulation;
}

namespace sfrdem::io {

inline constexpr std::uint32_t kSnapshotFormatVersion = 2;

struct SnapshotFrame {
  PositionFrame positions;  // step, time, periodic images, ids and positions
  bool with_velocities = false;
  std::vector<Vec3> velocities;  // one per particle when with_velocities, else empty
  std::vector<double> radius;    // one per particle; empty when read from a version-1 file
  std::vector<Group> group;      // one per particle
};

// The particles of a live simulation, in slot order.
SnapshotFrame snapshot_of(const Simulation& simulation, bool with_velocities);

// Written atomically (io::write_atomically): a reader never sees half a file.
void write_snapshot(const std::string& path, const SnapshotFrame& frame);
// Reads version 2 and version 1. Throws std::runtime_error naming the file when it cannot be read,
// is not a snapshot (wrong magic), has another format version, is truncated or too long, or fails
// its checksum.
SnapshotFrame read_snapshot(const std::string& path);

}  // namespace sfrdem::io
