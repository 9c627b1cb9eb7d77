#include "engine/block_layout.hpp"

#include <algorithm>
#include <cmath>

namespace sfrdem {

double BlockLayout::coordinate_of(const Vec3& x) const {
  if (coordinate == BlockCoordinate::radial) return std::hypot(x.x() - centre.x(), x.y() - centre.y());
  return x[static_cast<int>(coordinate)];
}

int BlockLayout::block_of(const Vec3& x) const {
  const int b = static_cast<int>(std::floor((coordinate_of(x) - lo) / width));
  return std::clamp(b, 0, count - 1);
}

BlockLayout choose_block_layout(const std::vector<Vec3>& x, const Boundaries& boundaries, double min_width,
                                int max_blocks, int min_particles) {
  BlockLayout layout;
  if (x.empty()) return layout;
  double lo = 0.0, hi = 0.0;
  if (boundaries.has_wedge()) {
    layout.coordinate = BlockCoordinate::radial;
    layout.centre = boundaries.wedge_centre();
    lo = INFINITY;
    hi = -INFINITY;
    for (const Vec3& p : x) {
      const double r = layout.coordinate_of(p);
      lo = std::min(lo, r);
      hi = std::max(hi, r);
    }
  } else {
    Vec3 bmin = x[0], bmax = x[0];
    for (const Vec3& p : x) {
      bmin = bmin.cwiseMin(p);
      bmax = bmax.cwiseMax(p);
    }
    for (int a = 0; a < 3; ++a)
      if (boundaries.periodic(a)) {
        bmin[a] = boundaries.lo()[a];
        bmax[a] = boundaries.hi()[a];
      }
    int axis = 0;
    const Vec3 extent = bmax - bmin;
    for (int a = 1; a < 3; ++a)
      if (extent[a] > extent[axis]) axis = a;
    layout.coordinate = static_cast<BlockCoordinate>(axis);
    layout.cyclic = boundaries.periodic(axis);
    lo = bmin[axis];
    hi = bmax[axis];
  }
  const double extent = std::max(hi - lo, 0.0);
  long count = static_cast<long>(std::floor(extent / min_width));
  count = std::min<long>(count, max_blocks);
  count = std::min<long>(count, static_cast<long>(x.size()) / std::max(min_particles, 1));
  count = std::max<long>(count, 1);
  if (layout.cyclic) {
    if (count < 4) count = 1;
    else if (count % 2 == 1) --count;
  }
  layout.count = static_cast<int>(count);
  layout.lo = lo;
  // A periodic axis is cut into exact fractions of its length; otherwise the blocks cover the packing.
  layout.width = count > 1 ? extent / static_cast<double>(count) : std::max(extent, min_width) + 1.0;
  layout.start.assign(layout.count + 1, 0);
  return layout;
}

}  // namespace sfrdem
