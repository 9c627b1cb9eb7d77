#include "engine/neighbor_list.hpp"

#include <algorithm>
#include <numeric>

namespace sfrdem {

std::size_t NeighborList::touching_count() const {
  return std::accumulate(touching.begin(), touching.end(), std::size_t{0});
}

void NeighborList::assign_owners() {
  owner.resize(entries());
  assign_owners(0, static_cast<std::uint32_t>(particles()));
}

void NeighborList::assign_owners(std::uint32_t first, std::uint32_t last) {
  for (std::uint32_t i = first; i < last; ++i) std::fill(owner.begin() + offset[i], owner.begin() + offset[i + 1], i);
}

std::size_t NeighborList::bytes() const {
  return (offset.capacity() + owner.capacity() + partner.capacity()) * sizeof(std::uint32_t) +
         shear.capacity() * sizeof(Vec3) + touching.capacity();
}

}  // namespace sfrdem
