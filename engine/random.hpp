#pragma once
// A small, portable random generator (SplitMix64): the same seed gives the same numbers on every
// platform and library, which std::uniform_real_distribution does not promise. Its whole state is
// one integer, so checkpoints carry it trivially.
#include <cstdint>

namespace sfrdem {

class Random {
 public:
  explicit Random(std::uint64_t seed = 0x5eed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  std::uint64_t state() const { return state_; }
  void set_state(std::uint64_t s) { state_ = s; }

 private:
  std::uint64_t state_;
};

}  // namespace sfrdem
