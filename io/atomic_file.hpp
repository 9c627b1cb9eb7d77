#pragma once
// Files are written to a temporary name beside their target and renamed into place, so that a killed
// run never leaves a truncated file that a later step would trust.
#include <cstddef>
#include <functional>
#include <iosfwd>
#include <string>

namespace sfrdem::io {

// Calls write(stream) on a temporary file, flushes it, and renames it to `path`. Throws
// std::runtime_error naming the path when anything fails; the target is then left untouched.
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                      bool binary = false);

// Removes, anywhere under `dir`, the temporaries that a killed writer left (NAME.tmp.PID): the files
// they were to become are whole at their previous version. Returns how many were removed.
std::size_t remove_stale_temporaries(const std::string& dir);

}  // namespace sfrdem::io
