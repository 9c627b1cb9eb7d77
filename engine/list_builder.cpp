#include "engine/list_builder.hpp"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

namespace sfrdem {

struct ListBuilder::Scan {
  const ParticleStore& p;
  const BlockLayout& layout;
  ListSettings settings;
  int block_axis;  // the block coordinate's axis, -1 for the radial one of a wedge
};

namespace {

// The cells to scan around one particle, as runs of cells consecutive along x: each run is one
// contiguous range of grid entries. At most 27.
struct CellRuns {
  std::uint32_t first[27], last[27];
  int count = 0;
};

// Where block b's owned partners can lie (block_layout.hpp): later slots of b itself, or the next
// block, which lies beyond b's upper face along the block axis when it is b + 1 (the wrap-around to
// block 0 is seen through images only).
struct OwnedSide {
  bool next_is_direct;
  // Per cell coordinate along the block axis: the layer of cells reaches b's upper face.
  std::vector<std::uint8_t> reaches_face;

  OwnedSide(const CellGrid& grid, const BlockLayout& layout, int block_axis, int b)
      : next_is_direct(layout.next(b) == b + 1) {
    if (block_axis < 0) return;
    const double face = layout.lo + (b + 1) * layout.width;
    reaches_face.resize(grid.dims()[block_axis]);
    for (std::size_t k = 0; k < reaches_face.size(); ++k) {
      const double edge = grid.upper_edge(block_axis, static_cast<int>(k));
      reaches_face[k] = edge + 1e-6 * (std::fabs(edge) + std::fabs(face) + 1.0) >= face;
    }
  }
};

// Half a stencil where it can be: within a block slots follow the cell index, so a cell before i's
// own holds no later slot of i's block. Such a cell can hold a partner i owns only through an image
// or from the next block. A cell that reaches no further than the upper face along the block axis and
// holds no image is skipped. Forward runs are scanned whole; i's own run from the first cell that may
// hold an owned partner; a backward run from its first such cell when the block axis is x (cells
// further along x reach further), else only its cells that may. With a radial (wedge) block
// coordinate every cell is scanned.
CellRuns owned_cell_runs(const CellGrid& grid, const std::vector<std::uint8_t>& cell_has_images, int block_axis,
                         const OwnedSide& side, int cx, int cy, int cz) {
  const auto dims = grid.dims();
  auto may_own_from = [&](int x, int y, int z) {
    if (cell_has_images[grid.index(x, y, z)]) return true;
    if (!side.next_is_direct) return false;
    if (block_axis < 0) return true;
    return side.reaches_face[block_axis == 0 ? x : (block_axis == 1 ? y : z)] != 0;
  };
  CellRuns runs;
  auto add = [&](int xa, int xb, int y, int z) {
    runs.first[runs.count] = grid.cell_begin(grid.index(xa, y, z));
    runs.last[runs.count++] = grid.cell_end(grid.index(xb, y, z));
  };
  const int x0 = std::max(cx - 1, 0), x1 = std::min(cx + 1, dims[0] - 1);
  const int y0 = std::max(cy - 1, 0), y1 = std::min(cy + 1, dims[1] - 1);
  const int z0 = std::max(cz - 1, 0), z1 = std::min(cz + 1, dims[2] - 1);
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
  return runs;
}

// The slots whose pairs with slot i block b owns: a later slot of b itself, or any slot of the next
// block (blocks are contiguous slot ranges; unsigned wrap-around makes each range test one
// comparison, and the second range is the next block when it wraps around a periodic axis).
struct OwnedRange {
  std::uint32_t i, upper, wrap_begin, wrap_end;
  bool contains(std::uint32_t j) const { return (j - i - 1u < upper - i - 1u) | (j - wrap_begin < wrap_end - wrap_begin); }
};

// The candidates of `runs` for a mobile owner at xi, eight at a time with AVX-512 masks (a run holds
// about 4 entries, so most take one masked step and no branch depends on their number); the listed
// ones' packed entries are compressed into kept[n...] in order. Exactly the scalar
// scan's tests and arithmetic (Eigen's squared norm sums (dx^2 + dy^2) + dz^2), so the lists are
// the same.
#if defined(__x86_64__) && defined(__GNUC__)
[[gnu::target("avx512f,avx512vl,avx512bw")]] std::size_t scan_runs_compress(
    const CellGrid& grid, const CellRuns& runs, const Vec3& xi, double ri, double skin, const OwnedRange& owned,
    std::uint32_t* kept) {
  std::size_t n = 0;
  const __m512d x = _mm512_set1_pd(xi.x()), y = _mm512_set1_pd(xi.y()), z = _mm512_set1_pd(xi.z());
  const __m512d r = _mm512_set1_pd(ri), s = _mm512_set1_pd(skin);
  const __m256i index_mask = _mm256_set1_epi32(static_cast<int>(NeighborList::kIndexMask));
  const __m256i after_i = _mm256_set1_epi32(static_cast<int>(owned.i + 1u));
  const __m256i own_span = _mm256_set1_epi32(static_cast<int>(owned.upper - owned.i - 1u));
  const __m256i wrap_begin = _mm256_set1_epi32(static_cast<int>(owned.wrap_begin));
  const __m256i wrap_span = _mm256_set1_epi32(static_cast<int>(owned.wrap_end - owned.wrap_begin));
  for (int run = 0; run < runs.count; ++run) {
    for (std::uint32_t e = runs.first[run], last = runs.last[run]; e < last; e += 8) {
      const __mmask8 lanes = last - e >= 8 ? 0xff : static_cast<__mmask8>((1u << (last - e)) - 1u);
      const __m256i packed = _mm256_maskz_loadu_epi32(lanes, grid.packed_entries() + e);
      const __m256i j = _mm256_and_si256(packed, index_mask);
      const __mmask8 mine = _mm256_cmplt_epu32_mask(_mm256_sub_epi32(j, after_i), own_span) |
                            _mm256_cmplt_epu32_mask(_mm256_sub_epi32(j, wrap_begin), wrap_span);
      const __m512d dx = _mm512_sub_pd(x, _mm512_maskz_loadu_pd(lanes, grid.xs() + e));
      const __m512d dy = _mm512_sub_pd(y, _mm512_maskz_loadu_pd(lanes, grid.ys() + e));
      const __m512d dz = _mm512_sub_pd(z, _mm512_maskz_loadu_pd(lanes, grid.zs() + e));
      const __m512d d2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)), _mm512_mul_pd(dz, dz));
      const __m512d cut = _mm512_add_pd(_mm512_add_pd(r, _mm512_maskz_loadu_pd(lanes, grid.radii() + e)), s);
      const __mmask8 take = lanes & mine & _mm512_cmp_pd_mask(d2, _mm512_mul_pd(cut, cut), _CMP_LT_OQ);
      _mm256_mask_compressstoreu_epi32(kept + n, take, packed);
      n += static_cast<std::size_t>(__builtin_popcount(take));
    }
  }
  return n;
}
#else
std::size_t scan_runs_compress(const CellGrid&, const CellRuns&, const Vec3&, double, double, const OwnedRange&,
                               std::uint32_t*) {
  throw std::logic_error("the compress scan needs an x86-64 build");
}
#endif

}  // namespace

void ListBuilder::fill_grid(const ParticleStore& p, std::vector<int> slot_cells, const Boundaries& boundaries,
                            double reach) {
  // Every particle in slot order (so that entry k is slot k, in the cell the sort found), then the
  // images through which periodic partners see them. A cell keeps the order given, and the lists
  // take a particle's direct partners before its images, so where the images come does not change a
  // list.
  const std::size_t n = p.size();
  entry_cell_ = std::move(slot_cells);
  entry_x_.assign(p.x.begin(), p.x.end());
  entry_radius_.assign(p.radius.begin(), p.radius.end());
  entry_packed_.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) entry_packed_[i] = NeighborList::pack(i, 0);
  if (boundaries.any()) {
    std::vector<std::uint8_t> codes;
    for (std::uint32_t i = 0; i < n; ++i) {
      codes.clear();
      boundaries.image_codes(p.x[i], reach, codes);
      for (std::uint8_t code : codes) {
        entry_x_.push_back(boundaries.transform(code).apply(p.x[i]));
        entry_radius_.push_back(p.radius[i]);
        entry_packed_.push_back(NeighborList::pack(i, code));
        entry_cell_.push_back(grid_.cell_of(entry_x_.back()));
      }
    }
  }
  grid_.fill(entry_x_, entry_packed_, entry_radius_, entry_cell_);
  // Cells holding images, whose ownership does not follow the slot order.
  cell_has_images_.assign(grid_.cell_count(), 0);
  for (std::size_t k = n; k < entry_packed_.size(); ++k) cell_has_images_[entry_cell_[k]] = 1;
}

void ListBuilder::list_block(const Scan& scan, int b, std::vector<std::uint32_t>& out,
                             std::vector<std::uint32_t>& count) const {
  const ParticleStore& p = scan.p;
  const BlockLayout& layout = scan.layout;
  const double skin = scan.settings.skin;
  // The slots whose pairs block b owns (OwnedRange).
  const int next = layout.next(b);
  const std::uint32_t block_end = layout.end(b);
  const std::uint32_t upper = next == b + 1 ? layout.end(next) : block_end;
  const std::uint32_t wrap_begin = next == 0 ? layout.begin(0) : 0, wrap_end = next == 0 ? layout.end(0) : 0;
  const OwnedSide side(grid_, layout, scan.block_axis, b);
  out.clear();
  std::vector<std::uint32_t> kept;
  for (std::uint32_t i = layout.begin(b); i < block_end; ++i) {
    const Vec3 xi = p.x[i];
    const double ri = p.radius[i];
    int cx, cy, cz;
    grid_.coordinates(entry_cell_[i], cx, cy, cz);
    const CellRuns runs = owned_cell_runs(grid_, cell_has_images_, scan.block_axis, side, cx, cy, cz);
    std::size_t candidates = 0;
    for (int r = 0; r < runs.count; ++r) candidates += runs.last[r] - runs.first[r];
    kept.resize(candidates);
    std::size_t n = 0;
    // The tests are combined without branches, since which candidates pass is unpredictable. Only
    // for an owner that is not mobile, when pairs of two such particles are excluded, is the
    // partner's group read; a mobile owner's runs are scanned eight at a time on the AVX-512 path.
    const OwnedRange owned{i, upper, wrap_begin, wrap_end};
    auto scan_runs = [&](auto only_mobile_partners) {
      for (int r = 0; r < runs.count; ++r)
        for (std::uint32_t e = runs.first[r]; e < runs.last[r]; ++e) {
          const std::uint32_t packed = grid_.packed(e);
          const std::uint32_t j = NeighborList::slot_of(packed);
          bool listed = owned.contains(j);
          if constexpr (decltype(only_mobile_partners)::value) listed &= p.group[j] == Group::mobile;
          const double cut = ri + grid_.radius(e) + skin;
          const bool close = (xi - grid_.position(e)).squaredNorm() < cut * cut;
          kept[n] = packed;
          n += listed & close;
        }
    };
    if (scan.settings.exclude_rigid_pairs && p.group[i] != Group::mobile) scan_runs(std::true_type{});
    else if (scan.settings.compress) n = scan_runs_compress(grid_, runs, xi, ri, skin, owned, kept.data());
    else scan_runs(std::false_type{});
    // Direct partners first, then those seen through images.
    const std::size_t before = out.size();
    for (std::size_t k = 0; k < n; ++k)
      if (!NeighborList::image_of(kept[k])) out.push_back(kept[k]);
    for (std::size_t k = 0; k < n; ++k)
      if (NeighborList::image_of(kept[k])) out.push_back(kept[k]);
    count[i] = static_cast<std::uint32_t>(out.size() - before);
  }
}

NeighborList ListBuilder::build(const ParticleStore& p, std::vector<int> slot_cells, const BlockLayout& layout,
                                const Boundaries& boundaries, const ListSettings& settings, Parallel& parallel) {
  const std::size_t n = p.size();
  double max_radius = 0.0;
  for (double r : p.radius) max_radius = std::max(max_radius, r);
  fill_grid(p, std::move(slot_cells), boundaries, 2.0 * max_radius + settings.skin);

  const int block_axis = layout.coordinate == BlockCoordinate::radial ? -1 : static_cast<int>(layout.coordinate);
  const Scan scan{p, layout, settings, block_axis};
  std::vector<std::vector<std::uint32_t>> partners(layout.count);
  std::vector<std::uint32_t> count(n, 0);
  parallel.for_each(layout.count, [&](std::size_t b) { list_block(scan, static_cast<int>(b), partners[b], count); });

  NeighborList fresh;
  fresh.offset.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) fresh.offset[i + 1] = fresh.offset[i] + count[i];
  const std::size_t entries = fresh.offset[n];
  fresh.partner.resize(entries);
  fresh.owner.resize(entries);
  fresh.shear.resize(entries);  // Eigen vectors: not initialised here, but below, block by block
  fresh.touching.assign(entries, 0);
  parallel.for_each(layout.count, [&](std::size_t bk) {
    const int b = static_cast<int>(bk);
    const std::uint32_t first = fresh.offset[layout.begin(b)];
    std::copy(partners[b].begin(), partners[b].end(), fresh.partner.begin() + first);
    fresh.assign_owners(layout.begin(b), layout.end(b));
    std::fill(fresh.shear.begin() + first, fresh.shear.begin() + fresh.offset[layout.end(b)], Vec3::Zero());
  });
  return fresh;
}

}  // namespace sfrdem
