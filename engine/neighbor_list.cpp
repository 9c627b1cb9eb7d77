#include "engine/neighbor_list.hpp"

#include <numeric>

namespace sfrdem {

std::size_t NeighborList::touching_count() const {
  return std::accumulate(touching.begin(), touching.end(), std::size_t{0});
}

std::size_t NeighborList::bytes() const {
  return (offset.capacity() + image_begin.capacity()) * sizeof(std::uint32_t) + partner.capacity() * sizeof(std::uint32_t) +
         shear.capacity() * sizeof(Vec3) + touching.capacity();
}

}  // namespace sfrdem
