#include "io/atomic_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string_view>
#include <unistd.h>
#include <vector>

namespace sfrdem::io {

namespace {
constexpr std::string_view kTemporaryMark = ".tmp.";

bool is_temporary_name(const std::string& name) {
  const std::size_t at = name.rfind(kTemporaryMark);
  if (at == std::string::npos) return false;
  const std::size_t digits = at + kTemporaryMark.size();
  return digits < name.size() &&
         std::all_of(name.begin() + static_cast<std::ptrdiff_t>(digits), name.end(), [](char c) { return c >= '0' && c <= '9'; });
}
}  // namespace

void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write, bool binary) {
  const std::string temporary = path + std::string(kTemporaryMark) + std::to_string(::getpid());
  // The cause (a full disk, a file too large, no permission) is what the failed system call left in errno.
  auto cause = [] { return std::string(" (") + std::strerror(errno) + ")"; };
  {
    errno = 0;
    std::ofstream out(temporary, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + temporary + cause());
    write(out);
    out.close();
    if (!out) {
      const std::string why = cause();
      std::remove(temporary.c_str());
      throw std::runtime_error("failed while writing " + path + why + "; the previous version, if any, is kept");
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string why = cause();
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot move " + temporary + " to " + path + why);
  }
}

std::size_t remove_stale_temporaries(const std::string& dir) {
  namespace fs = std::filesystem;
  std::vector<fs::path> stale;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file() && is_temporary_name(entry.path().filename().string())) stale.push_back(entry.path());
  for (const auto& p : stale) fs::remove(p);
  return stale.size();
}

}  // namespace sfrdem::io
