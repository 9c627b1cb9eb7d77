#pragma once
// A uniform grid of cells at least one interaction range wide, holding entries: real particles and
// the images through which periodic partners are seen. Used only while building neighbour lists.
#include "engine/vec3.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace sfrdem {

class CellGrid {
 public:
  // Covers [lo, hi] with cells no smaller than min_cell, and no more than max_cells cells.
  void set_geometry(const Vec3& lo, const Vec3& hi, double min_cell, std::size_t max_cells);
  int cell_of(const Vec3& x) const;
  std::size_t cell_count() const { return static_cast<std::size_t>(n_[0]) * n_[1] * n_[2]; }
  const std::array<int, 3>& dims() const { return n_; }
  int index(int ix, int iy, int iz) const { return ix + n_[0] * (iy + n_[1] * iz); }
  void coordinates(int cell, int& ix, int& iy, int& iz) const;
  // Upper edge along `axis` of the cells with coordinate k on that axis.
  double upper_edge(int axis, int k) const { return lo_[axis] + (k + 1) / inv_size_; }

  // Entries are given in order, each with its position, its packed slot and image, its radius and
  // its cell (cell_of its position, which the caller often knows already); fill() groups them by
  // cell and keeps that order within each cell.
  void fill(const std::vector<Vec3>& positions, const std::vector<std::uint32_t>& packed,
            const std::vector<double>& radii, const std::vector<int>& cells);
  std::uint32_t cell_begin(int cell) const { return start_[cell]; }
  std::uint32_t cell_end(int cell) const { return start_[cell + 1]; }
  Vec3 position(std::uint32_t e) const { return Vec3(x_[e], y_[e], z_[e]); }
  double radius(std::uint32_t e) const { return radius_[e]; }
  // The entries' coordinates, radii and packed slots as arrays, for a vectorised scan.
  const double* xs() const { return x_.data(); }
  const double* ys() const { return y_.data(); }
  const double* zs() const { return z_.data(); }
  const double* radii() const { return radius_.data(); }
  const std::uint32_t* packed_entries() const { return packed_.data(); }
  std::uint32_t packed(std::uint32_t e) const { return packed_[e]; }

 private:
  Vec3 lo_ = Vec3::Zero();
  double inv_size_ = 1.0;
  std::array<int, 3> n_{1, 1, 1};
  std::vector<std::uint32_t> start_;
  std::vector<double> x_, y_, z_, radius_;
  std::vector<std::uint32_t> packed_;
};

}  // namespace sfrdem
