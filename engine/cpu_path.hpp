#pragma once
// Which instruction set the hot loops of a step run with. The default build compiles those loops once
// per set (baseline x86-64, AVX2 with FMA, AVX-512) and each simulation picks the widest the CPU has,
// so the build every user runs is also the fast one. Every path gives the same bits: the engine forms
// no fused multiply-add on any path (-ffp-contract=off) and no sum's order depends on the vector width,
// so a result does not depend on the machine that computed it. A -DSFRDEM_NATIVE=ON build compiles
// everything for its build machine and has the baseline path only; so has a sanitizer build.
#include <string>
#include <vector>

namespace sfrdem {

enum class CpuPath { automatic, baseline, avx2, avx512 };

CpuPath parse_cpu_path(const std::string& name);  // "auto", "baseline", "avx2", "avx512"
const char* cpu_path_name(CpuPath path);
bool cpu_path_available(CpuPath path);       // compiled into this build and supported by this CPU
std::vector<CpuPath> available_cpu_paths();  // baseline first
// `automatic` becomes the widest available path; a path this build or CPU lacks is an error that
// names it and what is available.
CpuPath resolve_cpu_path(CpuPath requested);

}  // namespace sfrdem
