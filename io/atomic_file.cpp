#include "io/atomic_file.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace sfrdem::io {

void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write, bool binary) {
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temporary, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + temporary);
    write(out);
    out.flush();
    if (!out) {
      std::remove(temporary.c_str());
      throw std::runtime_error("failed while writing " + path);
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot move " + temporary + " to " + path);
  }
}

}  // namespace sfrdem::io
