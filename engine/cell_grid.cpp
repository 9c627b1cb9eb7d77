#include "engine/cell_grid.hpp"

#include <algorithm>
#include <cmath>

namespace sfrdem {

void CellGrid::set_geometry(const Vec3& lo, const Vec3& hi, double min_cell, std::size_t max_cells) {
  lo_ = lo;
  const Vec3 extent = (hi - lo).cwiseMax(Vec3::Constant(min_cell));
  double size = min_cell;
  // Sparse scenes (a pour into a tall empty box) would otherwise allocate mostly empty cells.
  const double volume = extent.x() * extent.y() * extent.z();
  if (volume / (size * size * size) > static_cast<double>(max_cells)) size = std::cbrt(volume / max_cells);
  inv_size_ = 1.0 / size;
  for (int a = 0; a < 3; ++a) n_[a] = std::max(1, static_cast<int>(std::ceil(extent[a] * inv_size_)));
}

int CellGrid::cell_of(const Vec3& x) const {
  int c[3];
  for (int a = 0; a < 3; ++a) {
    const double s = std::floor((x[a] - lo_[a]) * inv_size_);
    c[a] = s < 0.0 ? 0 : (s >= n_[a] ? n_[a] - 1 : static_cast<int>(s));
  }
  return index(c[0], c[1], c[2]);
}

void CellGrid::coordinates(int cell, int& ix, int& iy, int& iz) const {
  ix = cell % n_[0];
  iy = (cell / n_[0]) % n_[1];
  iz = cell / (n_[0] * n_[1]);
}

void CellGrid::fill(const std::vector<Vec3>& positions, const std::vector<std::uint32_t>& packed,
                    const std::vector<double>& radii, const std::vector<int>& cells) {
  const std::size_t n = positions.size();
  start_.assign(cell_count() + 1, 0);
  for (std::size_t e = 0; e < n; ++e) ++start_[cells[e] + 1];
  for (std::size_t c = 0; c < cell_count(); ++c) start_[c + 1] += start_[c];
  for (auto* a : {&x_, &y_, &z_, &radius_}) a->resize(n);
  packed_.resize(n);
  std::vector<std::uint32_t> cursor(start_.begin(), start_.end() - 1);
  for (std::size_t e = 0; e < n; ++e) {
    const std::uint32_t k = cursor[cells[e]]++;
    x_[k] = positions[e].x();
    y_[k] = positions[e].y();
    z_[k] = positions[e].z();
    radius_[k] = radii[e];
    packed_[k] = packed[e];
  }
}

}  // namespace sfrdem
