#pragma once
// gzip compression in memory, for the files users open with tools that read .gz themselves (OVITO
// and LAMMPS read gzipped dumps; sfrdem's own readers take .gz too: lammps_files.hpp).
#include <string>

namespace sfrdem::io {

// The gzip file (RFC 1952) holding `data`. Throws std::runtime_error if zlib fails.
std::string gzip(const std::string& data);

}  // namespace sfrdem::io
