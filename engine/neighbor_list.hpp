#pragma once
// Verlet lists with a skin, in compressed rows: the partners of slot i are entries
// [offset[i], offset[i+1]). Each pair appears once (see block_layout.hpp for who owns it). An entry
// packs the partner slot with the code of the image transform through which the owner sees it, and
// carries the contact's tangential history, expressed in the owner's frame.
#include "engine/vec3.hpp"

#include <cstdint>
#include <vector>

namespace sfrdem {

class NeighborList {
 public:
  static constexpr int kImageBits = 5;
  static constexpr int kIndexBits = 32 - kImageBits;
  static constexpr std::uint32_t kIndexMask = (1u << kIndexBits) - 1u;
  static constexpr std::size_t kMaxParticles = kIndexMask;

  static std::uint32_t pack(std::uint32_t slot, int image) {
    return slot | (static_cast<std::uint32_t>(image) << kIndexBits);
  }
  static std::uint32_t slot_of(std::uint32_t packed) { return packed & kIndexMask; }
  static int image_of(std::uint32_t packed) { return static_cast<int>(packed >> kIndexBits); }

  std::vector<std::uint32_t> offset{0};  // size particles + 1
  // The owner slot of every entry (the row it is in): the pair pass runs over a block's entries as
  // one flat loop, where most rows hold only a few entries.
  std::vector<std::uint32_t> owner;
  std::vector<std::uint32_t> partner;
  std::vector<Vec3> shear;               // tangential history per entry
  std::vector<std::uint8_t> touching;    // 1 while the pair overlaps

  std::size_t particles() const { return offset.size() - 1; }
  std::size_t entries() const { return partner.size(); }
  std::size_t touching_count() const;
  // Fills `owner` from `offset`, for the rows [first, last) (every row by default); `owner` must
  // already hold one element per entry when a range is given.
  void assign_owners();
  void assign_owners(std::uint32_t first, std::uint32_t last);
  std::size_t bytes() const;
};

}  // namespace sfrdem
