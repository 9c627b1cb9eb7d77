#include "engine/cpu_path.hpp"

#include "engine/cpu_path_dispatch.hpp"

#include <stdexcept>

namespace sfrdem {

CpuPath parse_cpu_path(const std::string& name) {
  if (name == "auto") return CpuPath::automatic;
  if (name == "baseline") return CpuPath::baseline;
  if (name == "avx2") return CpuPath::avx2;
  if (name == "avx512") return CpuPath::avx512;
  throw std::invalid_argument("unknown cpu path '" + name + "' (auto, baseline, avx2 or avx512)");
}

const char* cpu_path_name(CpuPath path) {
  switch (path) {
    case CpuPath::automatic: return "auto";
    case CpuPath::baseline: return "baseline";
    case CpuPath::avx2: return "avx2";
    case CpuPath::avx512: return "avx512";
  }
  return "?";
}

bool cpu_path_available(CpuPath path) {
  switch (path) {
    case CpuPath::automatic:
    case CpuPath::baseline: return true;
#if SFRDEM_CPU_PATHS
    // The levels the paths' target attributes (cpu_path_dispatch.hpp) compile for, as GCC defines them.
    case CpuPath::avx2: return __builtin_cpu_supports("x86-64-v3") != 0;
    case CpuPath::avx512: return __builtin_cpu_supports("x86-64-v4") != 0;
#else
    default: return false;
#endif
  }
  return false;
}

std::vector<CpuPath> available_cpu_paths() {
  std::vector<CpuPath> paths;
  for (const CpuPath p : {CpuPath::baseline, CpuPath::avx2, CpuPath::avx512})
    if (cpu_path_available(p)) paths.push_back(p);
  return paths;
}

CpuPath resolve_cpu_path(CpuPath requested) {
  if (requested == CpuPath::automatic) return available_cpu_paths().back();
  if (cpu_path_available(requested)) return requested;
  std::string have;
  for (const CpuPath p : available_cpu_paths()) have += std::string(have.empty() ? "" : ", ") + cpu_path_name(p);
  throw std::invalid_argument(std::string("cpu path '") + cpu_path_name(requested) +
                              "' is not available in this build on this CPU (available: " + have + ")");
}

}  // namespace sfrdem
