#pragma once
// A batch of touching pairs in structure-of-arrays form. The pair loop gathers touching pairs into
// it, the contact law then runs over the whole batch in one vectorised loop (the contact is long and
// its square root and divisions would otherwise stall one contact at a time), and the forces are
// scattered back in batch order. The order depends only on the block, so results stay identical for
// any number of threads.
#include "engine/contact_kernel.hpp"

#include <cstdint>

namespace sfrdem {

struct PairBatch {
  static constexpr int kCapacity = 128;
  int size = 0;
  // Which pair: list entry, owner slot, partner slot, image code (0: seen directly).
  alignas(64) std::uint32_t entry[kCapacity];
  alignas(64) std::uint32_t owner[kCapacity];
  alignas(64) std::uint32_t partner[kCapacity];
  alignas(64) std::uint8_t image[kCapacity];
  // Inputs. The square root and the divisions of the pair geometry are done here, vectorised.
  alignas(64) double dx[kCapacity], dy[kCapacity], dz[kCapacity], rsq[kCapacity];
  alignas(64) double ri[kCapacity], rj[kCapacity], mi[kCapacity], mj[kCapacity];
  // 1.0 for a frozen particle: doubles, so that the vectorised loop handles one element width only.
  alignas(64) double frozen_i[kCapacity], frozen_j[kCapacity];
  alignas(64) double vr1[kCapacity], vr2[kCapacity], vr3[kCapacity];
  alignas(64) double w1[kCapacity], w2[kCapacity], w3[kCapacity];
  // History in, history out.
  alignas(64) double s1[kCapacity], s2[kCapacity], s3[kCapacity];
  // Outputs.
  alignas(64) double overlap[kCapacity];
  alignas(64) double f1[kCapacity], f2[kCapacity], f3[kCapacity];
  alignas(64) double a1[kCapacity], a2[kCapacity], a3[kCapacity];
  alignas(64) double fn[kCapacity];

  bool full() const { return size == kCapacity; }

  template <class Law, bool kUpdateHistory>
  void compute(const ContactCoefficients& c, double dt) {
    const int n = size;
#pragma omp simd
    for (int k = 0; k < n; ++k) {
      const double r = std::sqrt(rsq[k]);
      const double radsum = ri[k] + rj[k];
      overlap[k] = radsum - r;
      // A frozen partner counts as infinitely heavy: m_eff is the other particle's mass (LAMMPS).
      const double pair_mass = mi[k] * mj[k] / (mi[k] + mj[k]);
      const double frozen_mass = frozen_j[k] != 0.0 ? mi[k] : pair_mass;
      const double meff = frozen_i[k] != 0.0 ? mj[k] : frozen_mass;
      contact_kernel<Law, kUpdateHistory>(c, dt, dx[k], dy[k], dz[k], r, overlap[k], ri[k] * rj[k] / radsum, vr1[k],
                                          vr2[k], vr3[k], w1[k], w2[k], w3[k], meff, s1[k], s2[k], s3[k], f1[k],
                                          f2[k], f3[k], a1[k], a2[k], a3[k], fn[k]);
    }
  }
};

}  // namespace sfrdem
