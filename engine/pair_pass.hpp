#pragma once
// The parts of a block's pair pass (Simulation::compute_block_pairs): the squared gaps of a chunk of
// list entries, the selection of the entries to visit, the queueing of a touching pair into a
// PairBatch and the scatter of the batch's results. All inline: the pass runs inside a function
// compiled for one CPU path with every call flattened into it (cpu_path_dispatch.hpp).
#include "engine/boundaries.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/pair_batch.hpp"
#include "engine/particle_store.hpp"

#include <algorithm>
#include <cstdint>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace sfrdem {

// Raw pointers to what the pair pass reads and writes: the loops write forces through them, and the
// compiler must not fear that those stores change the arrays' addresses.
struct PairArrays {
  const double* __restrict x;  // x, y, z of slot j at 3j
  const Vec3* __restrict v;
  const Vec3* __restrict omega;
  const double* __restrict radius;
  const double* __restrict mass;
  const Group* __restrict group;
  double* __restrict f;       // as x
  double* __restrict torque;  // as x
  const std::uint32_t* __restrict owner;
  const std::uint32_t* __restrict partner;
  Vec3* __restrict shear;
  std::uint8_t* __restrict touching;
  const ImageTransform* transforms;

  PairArrays(ParticleStore& p, NeighborList& list, const Boundaries& boundaries)
      : x(reinterpret_cast<const double*>(p.x.data())), v(p.v.data()), omega(p.omega.data()),
        radius(p.radius.data()), mass(p.mass.data()), group(p.group.data()),
        f(reinterpret_cast<double*>(p.f.data())), torque(reinterpret_cast<double*>(p.torque.data())),
        owner(list.owner.data()), partner(list.partner.data()), shear(list.shear.data()),
        touching(list.touching.data()), transforms(boundaries.transforms().data()) {}

  Vec3 position(std::uint32_t i) const { return Vec3(x[3 * i], x[3 * i + 1], x[3 * i + 2]); }
};

// Squared gap to contact of a chunk of listed pairs (negative: touching), as if every partner were
// seen directly. Scalar on purpose: the coordinates are scattered, and gathering them into vectors
// (what the compiler does unasked) measured 5 % slower on the chute benchmark than plain loads.
__attribute__((optimize("no-tree-vectorize"))) inline void chunk_gaps(
    const std::uint32_t* __restrict owner, const std::uint32_t* __restrict partner, std::uint32_t n,
    const double* __restrict xd, const double* __restrict radius, double* __restrict gap) {
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::size_t i = owner[k], j = partner[k] & NeighborList::kIndexMask;
    const double* xi = xd + 3 * i;
    const double* xj = xd + 3 * j;
    const double dx = xi[0] - xj[0], dy = xi[1] - xj[1], dz = xi[2] - xj[2];
    const double radsum = radius[i] + radius[j];
    gap[k] = dx * dx + dy * dy + dz * dz - radsum * radsum;
  }
}

// Which entries of a chunk the pair pass visits: those touching (gap < 0) and those seen through an
// image (whose gap the gap pass did not compute); `visit` gets their indices in order. `ended` gets
// the direct pairs that no longer touch but did (rare; their histories are cleared). Which pairs
// touch is unpredictable (half of them in a dense packing), so the selection has no branches; the
// AVX-512 form below takes 8 entries at a time (a compress), this one takes one (the same selection).
constexpr std::uint32_t kSelectWidth = 8;

inline std::uint32_t select_visits_from(std::uint32_t k, std::uint32_t visits, const double* __restrict gap,
                                        const std::uint32_t* __restrict partner,
                                        const std::uint8_t* __restrict touching, std::uint32_t n,
                                        std::uint32_t* __restrict visit, std::uint32_t* __restrict ended,
                                        std::uint32_t& endings) {
  for (; k < n; ++k) {
    const bool through_image = partner[k] > NeighborList::kIndexMask;
    visit[visits] = k;
    visits += (gap[k] < 0.0) | through_image;
    ended[endings] = k;
    endings += (gap[k] >= 0.0) & !through_image & (touching[k] != 0);
  }
  return visits;
}

inline std::uint32_t select_visits(const double* __restrict gap, const std::uint32_t* __restrict partner,
                                   const std::uint8_t* __restrict touching, std::uint32_t n,
                                   std::uint32_t* __restrict visit, std::uint32_t* __restrict ended,
                                   std::uint32_t& endings) {
  return select_visits_from(0, 0, gap, partner, touching, n, visit, ended, endings);
}

#if defined(__x86_64__) && defined(__GNUC__)
[[gnu::target("avx512f,avx512vl,avx512bw")]] inline std::uint32_t select_visits_compress(
    const double* __restrict gap, const std::uint32_t* __restrict partner, const std::uint8_t* __restrict touching,
    std::uint32_t n, std::uint32_t* __restrict visit, std::uint32_t* __restrict ended, std::uint32_t& endings) {
  std::uint32_t visits = 0, k = 0;
  const __m512d zero = _mm512_setzero_pd();
  const __m256i index_mask = _mm256_set1_epi32(static_cast<int>(NeighborList::kIndexMask));
  const __m256i lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (; k + kSelectWidth <= n; k += kSelectWidth) {
    const __m512d g = _mm512_loadu_pd(gap + k);
    const __m256i p = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(partner + k));
    const __mmask8 image = _mm256_cmpgt_epu32_mask(p, index_mask);
    const __mmask8 take = _mm512_cmp_pd_mask(g, zero, _CMP_LT_OQ) | image;
    const __m256i indices = _mm256_add_epi32(lanes, _mm256_set1_epi32(static_cast<int>(k)));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(visit + visits), _mm256_maskz_compress_epi32(take, indices));
    visits += static_cast<std::uint32_t>(__builtin_popcount(take));
    const __m128i was = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(touching + k));
    for (unsigned end = _mm_test_epi8_mask(was, was) & _mm512_cmp_pd_mask(g, zero, _CMP_GE_OQ) & ~image; end;
         end &= end - 1)
      ended[endings++] = k + static_cast<std::uint32_t>(__builtin_ctz(end));
  }
  return select_visits_from(k, visits, gap, partner, touching, n, visit, ended, endings);
}
#else
inline std::uint32_t select_visits_compress(const double* gap, const std::uint32_t* partner,
                                            const std::uint8_t* touching, std::uint32_t n, std::uint32_t* visit,
                                            std::uint32_t* ended, std::uint32_t& endings) {
  return select_visits(gap, partner, touching, n, visit, ended, endings);
}
#endif

// Queues the touching pair of entry e (owner i, partner j seen through `image`, separation d) for
// the batched contact law; the partner's velocity and spin are turned into the owner's frame.
inline void queue_pair(PairBatch& batch, const PairArrays& a, std::uint32_t e, std::uint32_t i, std::uint32_t j,
                       int image, double dx, double dy, double dz) {
  a.touching[e] = 1;
  const double ri = a.radius[i], rj = a.radius[j];
  const ImageTransform* t = image ? &a.transforms[image] : nullptr;
  const Vec3 vr = a.v[i] - (t ? t->rotate(a.v[j]) : a.v[j]);
  const Vec3 w = ri * a.omega[i] + rj * (t ? t->rotate(a.omega[j]) : a.omega[j]);
  const int k = batch.size++;
  batch.entry[k] = e;
  batch.owner[k] = i;
  batch.partner[k] = j;
  batch.image[k] = static_cast<std::uint8_t>(image);
  batch.dx[k] = dx;
  batch.dy[k] = dy;
  batch.dz[k] = dz;
  batch.rsq[k] = dx * dx + dy * dy + dz * dz;
  batch.ri[k] = ri;
  batch.rj[k] = rj;
  batch.mi[k] = a.mass[i];
  batch.mj[k] = a.mass[j];
  batch.frozen_i[k] = a.group[i] == Group::frozen ? 1.0 : 0.0;
  batch.frozen_j[k] = a.group[j] == Group::frozen ? 1.0 : 0.0;
  batch.vr1[k] = vr.x();
  batch.vr2[k] = vr.y();
  batch.vr3[k] = vr.z();
  batch.w1[k] = w.x();
  batch.w2[k] = w.y();
  batch.w3[k] = w.z();
  batch.s1[k] = a.shear[e].x();
  batch.s2[k] = a.shear[e].y();
  batch.s3[k] = a.shear[e].z();
}

// The largest overlap seen, as a fraction of the smaller diameter, and its pair.
struct OverlapRecord {
  double fraction = 0.0;
  std::uint32_t i = 0, j = 0;
  bool found = false;  // a pair set the record in this pass
};

// Scatters the forces, torques and histories of a computed batch back, and empties it. The batch is
// in list order, so consecutive pairs mostly share their owner: its force and torque stay in
// registers for the run (a pair's partner is never its owner, so nothing else writes them meanwhile)
// and every sum is formed in the same order as one pair at a time. Plain scalars: Eigen's small-vector
// update `a -= r * b` is not always inlined here.
inline void scatter_batch(PairBatch& batch, const PairArrays& a, OverlapRecord& largest) {
  if (batch.size == 0) return;
  double* __restrict fd = a.f;
  double* __restrict td = a.torque;
  std::uint32_t owner_slot = batch.owner[0];
  double fo[3] = {fd[3 * owner_slot], fd[3 * owner_slot + 1], fd[3 * owner_slot + 2]};
  double to[3] = {td[3 * owner_slot], td[3 * owner_slot + 1], td[3 * owner_slot + 2]};
  for (int k = 0; k < batch.size; ++k) {
    const std::uint32_t i = batch.owner[k], j = batch.partner[k], e = batch.entry[k];
    if (i != owner_slot) {
      for (int c = 0; c < 3; ++c) {
        fd[3 * owner_slot + c] = fo[c];
        td[3 * owner_slot + c] = to[c];
        fo[c] = fd[3 * i + c];
        to[c] = td[3 * i + c];
      }
      owner_slot = i;
    }
    const double ri = batch.ri[k], rj = batch.rj[k];
    Vec3 force(batch.f1[k], batch.f2[k], batch.f3[k]), arm(batch.a1[k], batch.a2[k], batch.a3[k]);
    for (int c = 0; c < 3; ++c) {
      fo[c] += force[c];
      to[c] -= ri * arm[c];
    }
    if (batch.image[k]) {  // the partner gets them in its own frame
      const ImageTransform& t = a.transforms[batch.image[k]];
      force = t.unrotate(force);
      arm = t.unrotate(arm);
    }
    for (int c = 0; c < 3; ++c) {
      fd[3 * j + c] -= force[c];
      td[3 * j + c] -= rj * arm[c];
    }
    a.shear[e] = Vec3(batch.s1[k], batch.s2[k], batch.s3[k]);
    // Divided out only when a new largest is found.
    const double smaller_diameter = 2.0 * std::min(ri, rj);
    if (batch.overlap[k] > largest.fraction * smaller_diameter) {
      largest.fraction = batch.overlap[k] / smaller_diameter;
      largest.i = i;
      largest.j = j;
      largest.found = true;
    }
  }
  for (int c = 0; c < 3; ++c) {
    fd[3 * owner_slot + c] = fo[c];
    td[3 * owner_slot + c] = to[c];
  }
  batch.size = 0;
}

}  // namespace sfrdem
