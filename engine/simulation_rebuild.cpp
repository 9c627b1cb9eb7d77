// Neighbour rebuilds: apply insertions and removals, bring particles back into the periodic domain,
// re-sort them by block and cell, rebuild the Verlet lists, and carry every tangential history over.
#include "engine/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sfrdem {

namespace {
constexpr std::uint32_t kNoOldSlot = std::numeric_limits<std::uint32_t>::max();

// Stable counting sort of `items` by key(item) in [0, buckets).
template <class Key>
void counting_sort(std::vector<std::uint32_t>& items, std::size_t buckets, Key key) {
  std::vector<std::uint32_t> count(buckets + 1, 0);
  for (std::uint32_t it : items) ++count[key(it) + 1];
  for (std::size_t b = 0; b < buckets; ++b) count[b + 1] += count[b];
  std::vector<std::uint32_t> out(items.size());
  for (std::uint32_t it : items) out[count[key(it)]++] = it;
  items.swap(out);
}
}  // namespace

void Simulation::rebuild() {
  const auto t0 = std::chrono::steady_clock::now();
  auto& p = particles_;
  const std::size_t old_listed = list_.particles();  // slots the old lists know

  // Insertions join as new slots at the end; they have no history yet.
  for (const ParticleState& q : pending_insertions_) {
    p.add(q);
    wall_shear_.resize(wall_shear_.size() + wall_slots_, Vec3::Zero());
    wall_touching_.push_back(0u);
    driven_origin_.push_back(q.x);
    driven_start_.push_back(time_);
    x_at_build_.push_back(q.x);
  }
  pending_insertions_.clear();
  const std::size_t n_all = p.size();
  pending_removal_.resize(n_all, 0);

  // Back into the primary domain; histories turn with the particle when a wedge face rotates it.
  std::vector<std::uint8_t> remap(n_all, 0);
  if (boundaries_.any()) {
    for (std::size_t i = 0; i < n_all; ++i) {
      const int code = boundaries_.remap(p.x[i], p.v[i], p.omega[i]);
      remap[i] = static_cast<std::uint8_t>(code);
      if (code) driven_origin_[i] = boundaries_.transform(code).apply(driven_origin_[i]);
      if (code && boundaries_.transform(code).rotates) {
        const ImageTransform& t = boundaries_.transform(code);
        for (int s = 0; s < wall_slots_; ++s) {
          Vec3& h = wall_shear_[i * wall_slots_ + s];
          h = t.rotate(h);
        }
      }
    }
  }

  std::vector<std::uint32_t> order;
  order.reserve(n_all);
  for (std::uint32_t i = 0; i < n_all; ++i) {
    if (pending_removal_[i]) ++removed_;
    else order.push_back(i);
  }
  pending_removal_.clear();
  removals_pending_ = false;

  // Blocks and cells from the kept particles.
  std::vector<Vec3> kept_x(order.size());
  double max_radius = 0.0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    kept_x[k] = p.x[order[k]];
    max_radius = std::max(max_radius, p.radius[order[k]]);
  }
  const double reach = 2.0 * max_radius + settings_.neighbor.skin;
  BlockLayout layout = choose_block_layout(kept_x, boundaries_, reach, settings_.neighbor.max_blocks,
                                           settings_.neighbor.min_particles_per_block);
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  if (!kept_x.empty()) {
    lo = hi = kept_x[0];
    for (const Vec3& x : kept_x) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
  }
  const double min_image = minimum_allowed_image_distance(2.0 * max_radius, settings_.neighbor.skin);
  for (int a = 0; a < 3; ++a)
    if (boundaries_.periodic(a)) {
      lo[a] = boundaries_.lo()[a];
      hi[a] = boundaries_.hi()[a];
      if (boundaries_.hi()[a] - boundaries_.lo()[a] < min_image)
        throw std::invalid_argument("periodic length along axis " + std::to_string(a) +
                                    " must be at least twice the interaction range " + std::to_string(reach));
    }
  if (boundaries_.has_wedge())
    for (const Vec3& x : kept_x) {
      const double rho = std::hypot(x.x() - boundaries_.wedge_centre().x(), x.y() - boundaries_.wedge_centre().y());
      if (boundaries_.minimum_image_distance_at(rho) < min_image)
        throw std::invalid_argument("a particle at distance " + std::to_string(rho) +
                                    " from the wedge axis would meet its own image: the wedge is too narrow there");
    }
  grid_.set_geometry(lo - Vec3::Constant(reach), hi + Vec3::Constant(reach), reach,
                     std::max<std::size_t>(4 * order.size(), 1024));

  // Sort by block, and by cell within a block, for memory locality and contiguous block ranges.
  std::vector<int> cell(n_all, 0), block(n_all, 0);
  for (std::uint32_t i : order) {
    cell[i] = grid_.cell_of(p.x[i]);
    block[i] = layout.block_of(p.x[i]);
  }
  counting_sort(order, grid_.cell_count(), [&](std::uint32_t i) { return static_cast<std::size_t>(cell[i]); });
  counting_sort(order, layout.count, [&](std::uint32_t i) { return static_cast<std::size_t>(block[i]); });
  layout.start.assign(layout.count + 1, 0);
  for (std::uint32_t i : order) ++layout.start[block[i] + 1];
  for (int b = 0; b < layout.count; ++b) layout.start[b + 1] += layout.start[b];

  std::vector<Vec3> shear_sorted(order.size() * wall_slots_);
  std::vector<std::uint8_t> remap_sorted(order.size());
  std::vector<std::uint32_t> touching_sorted(order.size());
  std::vector<Vec3> origin_sorted(order.size());
  std::vector<double> start_sorted(order.size());
  parallel_->for_each(ParticleStore::kArrays + 1, [&](std::size_t k) {
    if (k < ParticleStore::kArrays) {
      p.gather_array(static_cast<int>(k), order);
      return;
    }
    for (std::size_t n = 0; n < order.size(); ++n) {
      std::copy_n(wall_shear_.begin() + static_cast<std::ptrdiff_t>(order[n] * wall_slots_), wall_slots_,
                  shear_sorted.begin() + static_cast<std::ptrdiff_t>(n * wall_slots_));
      remap_sorted[n] = remap[order[n]];
      touching_sorted[n] = wall_touching_[order[n]];
      origin_sorted[n] = driven_origin_[order[n]];
      start_sorted[n] = driven_start_[order[n]];
    }
  });
  wall_shear_.swap(shear_sorted);
  wall_touching_.swap(touching_sorted);
  driven_origin_.swap(origin_sorted);
  driven_start_.swap(start_sorted);
  // Map new slots to the slots the old neighbour lists use.
  std::vector<std::uint32_t> new_to_old(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) new_to_old[k] = order[k] < old_listed ? order[k] : kNoOldSlot;

  layout_ = std::move(layout);
  NeighborList old_list = std::move(list_);
  build_lists();
  transfer_history(old_list, new_to_old, remap_sorted);
  x_at_build_ = p.x;
  wall_shift_at_build_.resize(walls_.size());
  for (std::size_t w = 0; w < walls_.size(); ++w) wall_shift_at_build_[w] = walls_[w].motion.velocity * time_;
  select_wall_candidates();
  rebuild_needed_ = false;
  ++stats_.rebuilds;
  stats_.listed_pairs = list_.entries();
  stats_.rebuild_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void Simulation::build_lists() {
  const auto& p = particles_;
  const std::size_t n = p.size();
  double max_radius = 0.0;
  for (double r : p.radius) max_radius = std::max(max_radius, r);
  const double skin = settings_.neighbor.skin;
  const double reach = 2.0 * max_radius + skin;

  // Grid entries: every particle, then the images through which periodic partners see it.
  std::vector<Vec3> entry_x;
  std::vector<std::uint32_t> entry_packed;
  entry_x.reserve(n + n / 4);
  entry_packed.reserve(n + n / 4);
  std::vector<std::uint8_t> codes;
  for (std::uint32_t i = 0; i < n; ++i) {
    entry_x.push_back(p.x[i]);
    entry_packed.push_back(NeighborList::pack(i, 0));
    if (!boundaries_.any()) continue;
    codes.clear();
    boundaries_.image_codes(p.x[i], reach, codes);
    for (std::uint8_t code : codes) {
      entry_x.push_back(boundaries_.transform(code).apply(p.x[i]));
      entry_packed.push_back(NeighborList::pack(i, code));
    }
  }
  grid_.fill(entry_x, entry_packed);

  const bool exclude = settings_.neighbor.exclude_rigid_pairs;
  std::vector<std::vector<std::uint32_t>> partners(layout_.count);
  std::vector<std::uint32_t> count(n, 0);
  const auto dims = grid_.dims();
  // Cells holding images, whose ownership does not follow the slot order (see below).
  std::vector<std::uint8_t> cell_has_images(grid_.cell_count(), 0);
  for (std::size_t c = 0; c < grid_.cell_count(); ++c)
    for (std::uint32_t e = grid_.cell_begin(static_cast<int>(c)); e < grid_.cell_end(static_cast<int>(c)); ++e)
      cell_has_images[c] |= NeighborList::image_of(grid_.packed(e)) != 0;
  const int block_axis = layout_.coordinate == BlockCoordinate::radial ? -1 : static_cast<int>(layout_.coordinate);
  parallel_->for_each(layout_.count, [&](std::size_t bk) {
    const int b = static_cast<int>(bk);
    // Pairs owned by block b: a later slot of b itself, or any slot of the next block. Blocks are
    // contiguous slot ranges, so ownership is two comparisons, with a second range when the next block
    // wraps around a periodic axis.
    const int next = layout_.next(b);
    const std::uint32_t block_end = layout_.end(b);
    const std::uint32_t upper = next == b + 1 ? layout_.end(next) : block_end;
    const std::uint32_t wrap_begin = next == 0 ? layout_.begin(0) : 0, wrap_end = next == 0 ? layout_.end(0) : 0;
    // Half a stencil where it can be: within a block slots follow the cell index, so a cell before
    // i's own holds no later slot of i's block. Such a cell can hold a partner i owns only through an
    // image or from the next block, whose particles lie beyond the block's upper face along the block
    // axis (the wrap-around to block 0 is seen through images only). A cell that reaches no further
    // than the face along that axis and holds no image is skipped. With a radial (wedge) block
    // coordinate every cell is scanned.
    const bool next_is_direct = next == b + 1;
    const double upper_face = layout_.lo + (b + 1) * layout_.width;
    auto may_own_from = [&](int x, int y, int z) {
      if (cell_has_images[grid_.index(x, y, z)]) return true;
      if (!next_is_direct) return false;
      if (block_axis < 0) return true;
      const int k = block_axis == 0 ? x : (block_axis == 1 ? y : z);
      const double edge = grid_.upper_edge(block_axis, k);
      return edge + 1e-6 * (std::fabs(edge) + std::fabs(upper_face) + 1.0) >= upper_face;
    };
    auto& out = partners[b];
    out.clear();
    std::vector<std::uint32_t> kept;
    for (std::uint32_t i = layout_.begin(b); i < block_end; ++i) {
      const Vec3 xi = p.x[i];
      const double ri = p.radius[i];
      const bool rigid_i = p.group[i] != Group::mobile;
      int cx, cy, cz;
      grid_.coordinates(grid_.cell_of(xi), cx, cy, cz);
      const int x0 = std::max(cx - 1, 0), x1 = std::min(cx + 1, dims[0] - 1);
      const int y0 = std::max(cy - 1, 0), y1 = std::min(cy + 1, dims[1] - 1);
      const int z0 = std::max(cz - 1, 0), z1 = std::min(cz + 1, dims[2] - 1);
      // The runs of cells to scan: the cells along x are consecutive, so a run of them is one
      // contiguous range of entries. Forward runs whole; i's own run from the first cell that may
      // hold an owned partner; a backward run from its first such cell when the block axis is x
      // (cells further along x reach further), else only its cells that may (at most 27 in all).
      std::uint32_t run_first[27], run_last[27];
      int runs = 0;
      auto add = [&](int xa, int xb, int y, int z) {
        run_first[runs] = grid_.cell_begin(grid_.index(xa, y, z));
        run_last[runs++] = grid_.cell_end(grid_.index(xb, y, z));
      };
      for (int z = z0; z <= z1; ++z)
        for (int y = y0; y <= y1; ++y) {
          if ((z > cz) | ((z == cz) & (y > cy))) {
            add(x0, x1, y, z);
          } else if ((z == cz) & (y == cy)) {
            add(x0 < cx && may_own_from(x0, y, z) ? x0 : cx, x1, y, z);
          } else {
            int xa = x0;
            while (xa <= x1 && !may_own_from(xa, y, z)) ++xa;
            if (xa <= x1 && (block_axis == 0 || xa == x0)) add(xa, x1, y, z);
            else if (xa <= x1)
              for (int x = xa; x <= x1; ++x)
                if (may_own_from(x, y, z)) add(x, x, y, z);
          }
        }
      std::size_t candidates = 0;
      for (int r = 0; r < runs; ++r) candidates += run_last[r] - run_first[r];
      kept.resize(candidates);
      std::size_t n = 0;
      // The tests are combined without branches, since which candidates pass is unpredictable.
      for (int r = 0; r < runs; ++r)
        for (std::uint32_t e = run_first[r]; e < run_last[r]; ++e) {
          const std::uint32_t packed = grid_.packed(e);
          const std::uint32_t j = NeighborList::slot_of(packed);
          // Each pair once: a later slot of block b, or any slot of the next block (blocks are
          // contiguous slot ranges; unsigned wrap-around makes each range test one comparison).
          const bool owned = (j - i - 1u < upper - i - 1u) | (j - wrap_begin < wrap_end - wrap_begin);
          const bool excluded = exclude & rigid_i & (p.group[j] != Group::mobile);
          const double cut = ri + p.radius[j] + skin;
          const bool close = (xi - grid_.position(e)).squaredNorm() < cut * cut;
          kept[n] = packed;
          n += owned & !excluded & close;
        }
      // Direct partners first, then those seen through images.
      const std::size_t before = out.size();
      for (std::size_t k = 0; k < n; ++k)
        if (!NeighborList::image_of(kept[k])) out.push_back(kept[k]);
      for (std::size_t k = 0; k < n; ++k)
        if (NeighborList::image_of(kept[k])) out.push_back(kept[k]);
      count[i] = static_cast<std::uint32_t>(out.size() - before);
    }
  });

  NeighborList fresh;
  fresh.offset.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) fresh.offset[i + 1] = fresh.offset[i] + count[i];
  const std::size_t entries = fresh.offset[n];
  fresh.partner.resize(entries);
  fresh.owner.resize(entries);
  fresh.shear.resize(entries);  // Eigen vectors: not initialised here, but below, block by block
  fresh.touching.assign(entries, 0);
  parallel_->for_each(layout_.count, [&](std::size_t bk) {
    const int b = static_cast<int>(bk);
    const std::uint32_t first = fresh.offset[layout_.begin(b)];
    std::copy(partners[b].begin(), partners[b].end(), fresh.partner.begin() + first);
    fresh.assign_owners(layout_.begin(b), layout_.end(b));
    std::fill(fresh.shear.begin() + first, fresh.shear.begin() + fresh.offset[layout_.end(b)], Vec3::Zero());
  });
  list_ = std::move(fresh);
}

void Simulation::select_wall_candidates() {
  // From the positions at the last rebuild and the walls where they were then, so that a restored
  // state selects exactly what the uninterrupted run did. A gap of at most one skin: until the next
  // rebuild neither the particle nor the wall moves more than half a skin.
  const double skin = settings_.neighbor.skin;
  const std::size_t walls = walls_.size();
  wall_candidates_.resize(static_cast<std::size_t>(layout_.count) * walls);
  parallel_->for_each(layout_.count, [&](std::size_t b) {
    for (std::size_t w = 0; w < walls; ++w) {
      const Wall& wall = walls_[w];
      const std::uint32_t wall_bits = wall.history_bits();
      std::vector<std::uint32_t>& out = wall_candidates_[b * walls + w];
      out.clear();
      std::visit(
          [&](const auto& shape) {
            for (std::uint32_t i = layout_.begin(static_cast<int>(b)); i < layout_.end(static_cast<int>(b)); ++i) {
              if (wall.acts_on_group(particles_.group[i]) &&
                  shape.within_reach(x_at_build_[i], particles_.radius[i] + skin, wall_shift_at_build_[w])) {
                out.push_back(i);
              } else {
                // Out of reach for a reason other than distance (the particle changed group): no
                // contact, so no history.
                forget_wall_history(i, wall_bits);
              }
            }
          },
          wall.shape);
    }
  });
}

double Simulation::largest_wall_shift() const {
  double largest = 0.0;
  for (std::size_t w = 0; w < walls_.size(); ++w)
    largest = std::max(largest, (walls_[w].motion.velocity * time_ - wall_shift_at_build_[w]).norm());
  return largest;
}

void Simulation::transfer_history(const NeighborList& old_list, const std::vector<std::uint32_t>& new_to_old,
                                  const std::vector<std::uint8_t>& remap_code) {
  // Walk the old touching pairs (far fewer than the new list entries) and find each one's new entry,
  // owned by either particle. A history is held by its pair's owner, in the owner's frame.
  const auto& transforms = boundaries_.transforms();
  std::vector<std::uint32_t> old_to_new(old_list.particles(), kNoOldSlot);
  for (std::uint32_t k = 0; k < new_to_old.size(); ++k)
    if (new_to_old[k] != kNoOldSlot) old_to_new[new_to_old[k]] = k;
  auto find = [&](std::uint32_t owner, std::uint32_t partner) -> std::uint32_t {
    for (std::uint32_t e = list_.offset[owner]; e < list_.offset[owner + 1]; ++e)
      if (NeighborList::slot_of(list_.partner[e]) == partner) return e;
    return kNoOldSlot;
  };
  const std::size_t old_n = old_list.particles();
  const std::size_t chunks = std::max<std::size_t>(1, std::min<std::size_t>(layout_.count, old_n / 256 + 1));
  // Every pair has exactly one new entry, so the chunks write disjoint entries.
  parallel_->for_each(chunks, [&](std::size_t c) {
    for (std::size_t oi = old_n * c / chunks; oi < old_n * (c + 1) / chunks; ++oi) {
      const std::uint32_t ni = old_to_new[oi];
      if (ni == kNoOldSlot) continue;
      for (std::uint32_t oe = old_list.offset[oi]; oe < old_list.offset[oi + 1]; ++oe) {
        if (!old_list.touching[oe]) continue;
        const std::uint32_t nj = old_to_new[NeighborList::slot_of(old_list.partner[oe])];
        if (nj == kNoOldSlot) continue;
        const Vec3& s = old_list.shear[oe];
        if (const std::uint32_t e = find(ni, nj); e != kNoOldSlot) {
          list_.shear[e] = transforms[remap_code[ni]].rotate(s);
          list_.touching[e] = 1;
        } else if (const std::uint32_t f = find(nj, ni); f != kNoOldSlot) {
          // The partner owns the pair now: the history seen from it is -s, turned into its frame.
          const Vec3 seen = transforms[NeighborList::image_of(old_list.partner[oe])].unrotate(-s);
          list_.shear[f] = transforms[remap_code[nj]].rotate(seen);
          list_.touching[f] = 1;
        }
      }
    }
  });
}

}  // namespace sfrdem
