#pragma once
// Little-endian binary encoding for the measurement state (profile accumulators, flow-rate series)
// and the snapshot files. Values are written byte by byte, so the files read the same on any
// machine; doubles travel as their IEEE-754 bit patterns, so a round trip is exact.
#include "engine/vec3.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sfrdem::binary {

inline void put_u64(std::ostream& out, std::uint64_t v) {
  char b[8];
  for (int k = 0; k < 8; ++k) b[k] = static_cast<char>((v >> (8 * k)) & 0xffu);
  out.write(b, 8);
}
inline void put_u32(std::ostream& out, std::uint32_t v) {
  char b[4];
  for (int k = 0; k < 4; ++k) b[k] = static_cast<char>((v >> (8 * k)) & 0xffu);
  out.write(b, 4);
}
inline void put_f64(std::ostream& out, double v) { put_u64(out, std::bit_cast<std::uint64_t>(v)); }
inline void put_vec3(std::ostream& out, const Vec3& v) {
  for (int k = 0; k < 3; ++k) put_f64(out, v[k]);
}

// Reads from a stream and names `what` (a file, or "profile state") in every error.
class Reader {
 public:
  Reader(std::istream& in, std::string what) : in_(in), what_(std::move(what)) {}

  std::uint64_t u64() {
    unsigned char b[8];
    read(b, 8);
    std::uint64_t v = 0;
    for (int k = 0; k < 8; ++k) v |= std::uint64_t{b[k]} << (8 * k);
    return v;
  }
  std::uint32_t u32() {
    unsigned char b[4];
    read(b, 4);
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v |= std::uint32_t{b[k]} << (8 * k);
    return v;
  }
  double f64() { return std::bit_cast<double>(u64()); }
  Vec3 vec3() {
    Vec3 v;
    for (int k = 0; k < 3; ++k) v[k] = f64();
    return v;
  }
  // A length read from the file, checked against a bound so that a corrupt count cannot ask for
  // an absurd allocation.
  std::uint64_t count(std::uint64_t limit) {
    const std::uint64_t n = u64();
    if (n > limit) fail("is corrupt (a count of " + std::to_string(n) + " exceeds " + std::to_string(limit) + ")");
    return n;
  }
  void expect_tag(const char (&tag)[9]) {
    char b[8];
    read(b, 8);
    if (std::memcmp(b, tag, 8) != 0) fail(std::string("is not ") + tag + " data (wrong magic)");
  }
  [[noreturn]] void fail(const std::string& reason) const { throw std::runtime_error(what_ + ": " + reason); }

 private:
  void read(void* b, std::size_t n) {
    in_.read(static_cast<char*>(b), static_cast<std::streamsize>(n));
    if (!in_) fail("is truncated");
  }
  std::istream& in_;
  std::string what_;
};

inline void put_tag(std::ostream& out, const char (&tag)[9]) { out.write(tag, 8); }

inline void put_f64s(std::ostream& out, const std::vector<double>& values) {
  put_u64(out, values.size());
  for (double v : values) put_f64(out, v);
}
// Capacity to reserve for `n` items read from a file: capped, so that a corrupt count is caught as a
// truncated file rather than by a huge allocation.
inline std::size_t reserve_for(std::uint64_t n) { return static_cast<std::size_t>(std::min<std::uint64_t>(n, 1u << 16)); }

inline std::vector<double> get_f64s(Reader& in, std::uint64_t limit) {
  const auto n = in.count(limit);
  std::vector<double> values;
  values.reserve(reserve_for(n));
  for (std::uint64_t k = 0; k < n; ++k) values.push_back(in.f64());
  return values;
}

}  // namespace sfrdem::binary
