#pragma once
// Blocks of space owned by tasks. Particles are sorted by block at every neighbour rebuild, so block b
// holds the slots [start[b], start[b+1]). Blocks are at least one interaction range wide, so a pair
// joins a block to itself or to its neighbour. Each pair is owned by the lower block (cyclically), so
// the forces of block b are written only by the tasks of blocks b and b-1: running even blocks and
// then odd blocks (or the equivalent task graph) needs no atomics, and because the blocks depend on
// the geometry only, the summation order, hence every bit of the result, is the same for any number
// of threads.
#include "engine/boundaries.hpp"

#include <cstdint>
#include <vector>

namespace sfrdem {

struct BlockLayout {
  BlockCoordinate coordinate = BlockCoordinate::x;
  Vec3 centre = Vec3::Zero();  // axis of the radial coordinate
  double lo = 0.0;
  double width = 1.0;
  int count = 1;
  bool cyclic = false;
  std::vector<std::uint32_t> start{0, 0};

  double coordinate_of(const Vec3& x) const;
  int block_of(const Vec3& x) const;
  // The block into which the pairs owned by b may also write, or -1.
  int next(int b) const { return count == 1 ? -1 : (b + 1 < count ? b + 1 : (cyclic ? 0 : -1)); }
  int previous(int b) const { return count == 1 ? -1 : (b > 0 ? b - 1 : (cyclic ? count - 1 : -1)); }
  std::uint32_t begin(int b) const { return start[b]; }
  std::uint32_t end(int b) const { return start[b + 1]; }
  bool same_shape(const BlockLayout& o) const { return count == o.count && cyclic == o.cyclic; }
};

// Chooses the coordinate (radial in a wedge, else the longest axis of the packing) and the number of
// blocks: as many as fit at `min_width` each, at most `max_blocks`, and at least ~`min_particles`
// particles per block; a cyclic (periodic) axis gets 1 or an even number >= 4.
BlockLayout choose_block_layout(const std::vector<Vec3>& x, const Boundaries& boundaries, double min_width,
                                int max_blocks, int min_particles);

}  // namespace sfrdem
