#pragma once
// A whole file as text, for the tests that compare what was written (empty when it cannot be read).
#include <fstream>
#include <sstream>
#include <string>

namespace sfrdem::testing {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace sfrdem::testing
