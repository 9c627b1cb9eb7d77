#pragma once
// The engine's own helper for running a hot loop on a chosen path (cpu_path.hpp). `on_cpu_path(path, f)`
// calls f inside a function compiled for that instruction set with every call in f inlined into it
// (`flatten`), so that the loops of f are vectorised for the set. A callee that cannot be inlined runs
// its baseline code: slower, never wrong, and never an instruction the CPU lacks.
#include "engine/cpu_path.hpp"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(SFRDEM_SINGLE_CPU_PATH)
#define SFRDEM_CPU_PATHS 1
#else
#define SFRDEM_CPU_PATHS 0
#endif

namespace sfrdem {
namespace cpu_path_detail {
#if SFRDEM_CPU_PATHS
// x86-64-v3 (AVX2, FMA, BMI2) and x86-64-v4 (v3 and AVX-512 F/VL/BW/DQ/CD), as GCC defines the levels.
// 256-bit vectors on both: the loops gain nothing from 512-bit ones, and some CPUs clock down for them.
template <class F>
[[gnu::flatten, gnu::target("arch=x86-64-v3")]] void run_avx2(const F& f) {
  f();
}
template <class F>
[[gnu::flatten, gnu::target("arch=x86-64-v4,prefer-vector-width=256")]] void run_avx512(const F& f) {
  f();
}
#endif
}  // namespace cpu_path_detail

// Whether code running for `path` may call functions compiled for AVX-512 F, VL and BW (behind a
// target attribute): on the AVX-512 path, or in a native build for a CPU that has them.
inline bool avx512_on(CpuPath path) {
#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512BW__)
  (void)path;
  return true;
#elif defined(__x86_64__) && defined(__GNUC__)
  return path == CpuPath::avx512;
#else
  (void)path;
  return false;
#endif
}

// Whether code running for `path` has 256-bit vectors, so that GCC's four-lane vectors of doubles
// (motion_kernels.hpp) are single instructions: on the AVX2 and AVX-512 paths, or in a native build
// for a CPU with AVX. The baseline path's SSE2 emulates them in halves and their shuffles element by
// element, measured 1.4 to 1.8 times slower than one particle at a time there.
inline bool vectors256_on(CpuPath path) {
#if defined(__AVX__)
  (void)path;
  return true;
#else
  return path != CpuPath::baseline;
#endif
}

template <class F>
void on_cpu_path(CpuPath path, const F& f) {
#if SFRDEM_CPU_PATHS
  if (path == CpuPath::avx512) return cpu_path_detail::run_avx512(f);
  if (path == CpuPath::avx2) return cpu_path_detail::run_avx2(f);
#else
  (void)path;
#endif
  f();
}

}  // namespace sfrdem
