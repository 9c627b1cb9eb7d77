#pragma once
// The bookkeeping shared by the silo and Couette profiles: an averaging window cut into contiguous
// time blocks, horizontal slices, bins along one coordinate, and per (block, slice, bin) the sample
// count, sum and sum of squares. The blocks are fine (by default one per pair of frames): the
// statistical error of a bin, or of anything fitted to a profile, is the blocked jackknife over them
// (measure/blocked_jackknife.hpp), which groups them as long as their correlation requires.
#include "sfr/profile.hpp"

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace sfrdem {

namespace binary {
class Reader;
}

// The window [start, end] cut into `count` blocks of equal duration. A pair of frames belongs to
// the window when both frames do, and to the block holding the midpoint of their times.
struct TimeBlocks {
  double start = 0.0;
  double end = 0.0;
  int count = 10;

  void validate(const char* who) const;
  // Frame times are step x dt in floating point; a frame within this of an end counts as inside.
  double tolerance() const;
  bool contains(double t) const;
  std::optional<int> block_of(double t_first, double t_second) const;
  bool operator==(const TimeBlocks&) const = default;
};

// The time blocks first <= b < last; {0, 0} is none.
struct BlockRange {
  int first = 0;
  int last = 0;
  bool contains(int b) const { return b >= first && b < last; }
};

// An open interval lo < z < hi (the thesis's slices |z - z0| < d/2 and 3d < z < 8d).
struct Slice {
  double lo = 0.0;
  double hi = 0.0;
  bool contains(double z) const { return z > lo && z < hi; }
  double thickness() const { return hi - lo; }
  bool operator==(const Slice&) const = default;
};

// `count` bins of width `width` covering [lo, lo + count width).
struct BinAxis {
  double lo = 0.0;
  double width = 1.0;
  int count = 0;

  // Bins of width `width` covering [lo, hi); hi - lo must be a whole number of widths.
  static BinAxis covering(double lo, double hi, double width, const char* who);
  int bin_of(double coordinate) const;  // -1 outside
  double centre(int bin) const { return lo + (bin + 0.5) * width; }
  bool operator==(const BinAxis&) const = default;
};

struct BinTotals {
  std::uint64_t count = 0;
  double sum = 0.0;
  double sum_squares = 0.0;
  double mean() const { return count ? sum / static_cast<double>(count) : 0.0; }
  void add(double v) {
    ++count;
    sum += v;
    sum_squares += v * v;
  }
  void add(const BinTotals& o) {
    count += o.count;
    sum += o.sum;
    sum_squares += o.sum_squares;
  }
};

class BlockedBins {
 public:
  BlockedBins(TimeBlocks window, BinAxis axis, std::vector<Slice> slices);

  const TimeBlocks& window() const { return window_; }
  const BinAxis& axis() const { return axis_; }
  const std::vector<Slice>& slices() const { return slices_; }

  // One sample at height z and bin coordinate `coordinate`, entering every slice that holds z.
  void add(int block, double z, double coordinate, double value);
  void count_pair(int block) { ++pairs_[block]; }

  std::uint64_t pairs(int block) const { return pairs_[block]; }
  std::uint64_t pairs() const;
  const BinTotals& totals(int block, int slice, int bin) const { return totals_[index(block, slice, bin)]; }
  BinTotals pooled(int slice, int bin) const;

  // Profiles of bin values. `value_of(totals, pairs, centre)` turns a bin's totals (over `pairs`
  // frame pairs) into the reported value, for example the mean or a flux, or NaN where the value is
  // undefined (a mean of no samples). An undefined value is reported as 0, with its `samples` entry 0
  // telling why, so that sums and fits over a profile stay finite.
  using BinValue = std::function<double(const BinTotals&, std::uint64_t pairs, double centre)>;
  // Pooled over every block, with each bin's blocked-jackknife standard error over the blocks
  // (measure/blocked_jackknife.hpp; NaN for a single block or where it cannot be measured).
  sfr::Profile pooled_profile(int slice, const std::string& coordinate, const std::string& quantity,
                              const BinValue& value_of) const;
  // Pooled over the blocks in `over` except those in `left_out`, without uncertainties: what the
  // jackknife of a quantity read off the profile needs, and profiles of parts of the window.
  sfr::Profile profile(int slice, BlockRange over, BlockRange left_out, const std::string& coordinate,
                       const std::string& quantity, const BinValue& value_of) const;

  void save(std::ostream& out) const;
  // Reads a state saved by save() into bins built with the same window, axis and slices.
  void load(binary::Reader& in);

 private:
  std::size_t index(int block, int slice, int bin) const {
    return (static_cast<std::size_t>(block) * slices_.size() + slice) * axis_.count + bin;
  }
  TimeBlocks window_;
  BinAxis axis_;
  std::vector<Slice> slices_;
  std::vector<BinTotals> totals_;     // block-major, then slice, then bin
  std::vector<std::uint64_t> pairs_;  // per block
};

}  // namespace sfrdem
