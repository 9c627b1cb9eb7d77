// Neighbour rebuilds: apply insertions and removals, bring particles back into the periodic domain,
// re-sort them by block and cell, rebuild the Verlet lists, and carry every tangential history over.
#include "engine/simulation.hpp"

#include "engine/cpu_path_dispatch.hpp"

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
  const std::size_t old_listed = list_.particles();  // slots the old lists know
  apply_insertions();
  const std::vector<std::uint8_t> remap = bring_into_domain();
  std::vector<std::uint32_t> order = kept_slots();
  BlockLayout layout = plan_layout(order);
  std::vector<int> slot_cells = sort_by_block_and_cell(order, layout);
  const std::vector<std::uint8_t> remap_sorted = reorder_particles(order, remap);
  // Map new slots to the slots the old neighbour lists use.
  std::vector<std::uint32_t> new_to_old(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) new_to_old[k] = order[k] < old_listed ? order[k] : kNoOldSlot;

  layout_ = std::move(layout);
  NeighborList old_list = std::move(list_);
  list_ = list_builder_.build(particles_, std::move(slot_cells), layout_, boundaries_,
                              {settings_.neighbor.skin, settings_.neighbor.exclude_rigid_pairs,
                               avx512_on(settings_.cpu_path)},
                              *parallel_);
  transfer_history(old_list, new_to_old, remap_sorted);
  x_at_build_ = particles_.x;
  wall_shift_at_build_.resize(walls_.size());
  for (std::size_t w = 0; w < walls_.size(); ++w) wall_shift_at_build_[w] = walls_[w].motion.velocity * time_;
  select_wall_candidates();
  rebuild_needed_ = false;
  ++stats_.rebuilds;
  stats_.listed_pairs = list_.entries();
  stats_.rebuild_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void Simulation::apply_insertions() {
  // Insertions join as new slots at the end; they have no history yet.
  for (const ParticleState& q : pending_insertions_) {
    particles_.add(q);
    wall_shear_.resize(wall_shear_.size() + wall_slots_, Vec3::Zero());
    wall_touching_.push_back(0u);
    driven_origin_.push_back(q.x);
    driven_start_.push_back(time_);
    x_at_build_.push_back(q.x);
  }
  pending_insertions_.clear();
}

std::vector<std::uint8_t> Simulation::bring_into_domain() {
  // Back into the primary domain; histories turn with the particle when a wedge face rotates it.
  auto& p = particles_;
  std::vector<std::uint8_t> remap(p.size(), 0);
  if (!boundaries_.any()) return remap;
  for (std::size_t i = 0; i < p.size(); ++i) {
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
  return remap;
}

std::vector<std::uint32_t> Simulation::kept_slots() {
  const std::size_t n_all = particles_.size();
  pending_removal_.resize(n_all, 0);
  std::vector<std::uint32_t> order;
  order.reserve(n_all);
  for (std::uint32_t i = 0; i < n_all; ++i) {
    if (pending_removal_[i]) ++removed_;
    else order.push_back(i);
  }
  pending_removal_.clear();
  removals_pending_ = false;
  return order;
}

BlockLayout Simulation::plan_layout(const std::vector<std::uint32_t>& order) {
  // Blocks and cells from the kept particles.
  std::vector<Vec3> kept_x(order.size());
  double max_radius = 0.0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    kept_x[k] = particles_.x[order[k]];
    max_radius = std::max(max_radius, particles_.radius[order[k]]);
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
  list_builder_.grid().set_geometry(lo - Vec3::Constant(reach), hi + Vec3::Constant(reach), reach,
                                    std::max<std::size_t>(4 * order.size(), 1024));
  return layout;
}

std::vector<int> Simulation::sort_by_block_and_cell(std::vector<std::uint32_t>& order, BlockLayout& layout) const {
  // By block, and by cell within a block, for memory locality and contiguous block ranges.
  const CellGrid& grid = list_builder_.grid();
  std::vector<int> cell(particles_.size(), 0), block(particles_.size(), 0);
  for (std::uint32_t i : order) {
    cell[i] = grid.cell_of(particles_.x[i]);
    block[i] = layout.block_of(particles_.x[i]);
  }
  counting_sort(order, grid.cell_count(), [&](std::uint32_t i) { return static_cast<std::size_t>(cell[i]); });
  counting_sort(order, layout.count, [&](std::uint32_t i) { return static_cast<std::size_t>(block[i]); });
  layout.start.assign(layout.count + 1, 0);
  for (std::uint32_t i : order) ++layout.start[block[i] + 1];
  for (int b = 0; b < layout.count; ++b) layout.start[b + 1] += layout.start[b];
  std::vector<int> slot_cells(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) slot_cells[k] = cell[order[k]];
  return slot_cells;
}

std::vector<std::uint8_t> Simulation::reorder_particles(const std::vector<std::uint32_t>& order,
                                                        const std::vector<std::uint8_t>& remap) {
  // Every per-particle array into the new order, the particle store's arrays concurrently.
  std::vector<Vec3> shear_sorted(order.size() * wall_slots_);
  std::vector<std::uint8_t> remap_sorted(order.size());
  std::vector<std::uint32_t> touching_sorted(order.size());
  std::vector<Vec3> origin_sorted(order.size());
  std::vector<double> start_sorted(order.size());
  parallel_->for_each(ParticleStore::kArrays + 1, [&](std::size_t k) {
    if (k < ParticleStore::kArrays) {
      particles_.gather_array(static_cast<int>(k), order);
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
  return remap_sorted;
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
