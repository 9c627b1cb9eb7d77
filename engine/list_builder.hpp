#pragma once
// Builds the Verlet lists at a neighbour rebuild, once the particles are sorted by block and cell
// (Simulation::rebuild): a cell grid holds every particle and the images through which periodic
// partners see it, then each block lists, in parallel, the pairs it owns (block_layout.hpp) that lie
// within the interaction range plus the skin. The lists depend on the slot order only, never on the
// number of threads.
#include "engine/block_layout.hpp"
#include "engine/boundaries.hpp"
#include "engine/cell_grid.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/parallel.hpp"
#include "engine/particle_store.hpp"

#include <cstdint>
#include <vector>

namespace sfrdem {

struct ListSettings {
  double skin = 0.1;
  bool exclude_rigid_pairs = true;  // pairs of two non-mobile particles are never listed
  bool compress = false;  // scan runs of candidates with AVX-512 masks (the CPU must have them)
};

class ListBuilder {
 public:
  // The grid the particles are sorted by: its geometry is set before the sort, and the lists are
  // built on the same cells.
  CellGrid& grid() { return grid_; }
  const CellGrid& grid() const { return grid_; }

  // Fresh lists for the sorted particles (slot_cells: each slot's grid cell, known from the sort):
  // partners and owners filled, histories zero, none touching.
  NeighborList build(const ParticleStore& p, std::vector<int> slot_cells, const BlockLayout& layout,
                     const Boundaries& boundaries, const ListSettings& settings, Parallel& parallel);

 private:
  struct Scan;  // one block's view of the grid while it lists its pairs
  void fill_grid(const ParticleStore& p, std::vector<int> slot_cells, const Boundaries& boundaries, double reach);
  void list_block(const Scan& scan, int b, std::vector<std::uint32_t>& out, std::vector<std::uint32_t>& count) const;

  CellGrid grid_;
  std::vector<std::uint8_t> cell_has_images_;  // per cell: it holds an image entry
  std::vector<Vec3> entry_x_;                  // scratch of fill_grid
  std::vector<std::uint32_t> entry_packed_;
  std::vector<double> entry_radius_;
  std::vector<int> entry_cell_;  // the first p.size() are the slots' cells
};

}  // namespace sfrdem
