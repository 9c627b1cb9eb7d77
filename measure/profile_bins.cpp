#include "measure/profile_bins.hpp"

#include "measure/blocked_jackknife.hpp"
#include "measure/profile_serialization.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sfrdem {

void TimeBlocks::validate(const char* who) const {
  if (!std::isfinite(start) || !std::isfinite(end) || !(end > start))
    throw std::invalid_argument(std::string(who) + ": the averaging window needs finite t_start < t_end (got " +
                                std::to_string(start) + ", " + std::to_string(end) + ")");
  if (count < 1) throw std::invalid_argument(std::string(who) + ": the number of time blocks must be at least 1");
}

double TimeBlocks::tolerance() const { return 1e-9 * (1.0 + std::max(std::abs(start), std::abs(end))); }

bool TimeBlocks::contains(double t) const { return t >= start - tolerance() && t <= end + tolerance(); }

std::optional<int> TimeBlocks::block_of(double t_first, double t_second) const {
  if (!contains(t_first) || !contains(t_second)) return std::nullopt;
  const double midpoint = 0.5 * (t_first + t_second);
  const int block = static_cast<int>(std::floor((midpoint - start) / (end - start) * count));
  return std::clamp(block, 0, count - 1);
}

BinAxis BinAxis::covering(double lo, double hi, double width, const char* who) {
  if (!(width > 0.0) || !(hi > lo))
    throw std::invalid_argument(std::string(who) + ": bins need a positive width and lo < hi");
  const double n = (hi - lo) / width;
  const double whole = std::round(n);
  if (std::abs(n - whole) > 1e-9 * std::max(1.0, n))
    throw std::invalid_argument(std::string(who) + ": the range [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                ") is not a whole number of bins of width " + std::to_string(width));
  return {lo, width, static_cast<int>(whole)};
}

int BinAxis::bin_of(double coordinate) const {
  const double k = std::floor((coordinate - lo) / width);
  return (k >= 0.0 && k < count) ? static_cast<int>(k) : -1;
}

BlockedBins::BlockedBins(TimeBlocks window, BinAxis axis, std::vector<Slice> slices)
    : window_(window), axis_(axis), slices_(std::move(slices)) {
  window_.validate("velocity profile");
  if (axis_.count < 1) throw std::invalid_argument("velocity profile: no bins");
  if (slices_.empty()) throw std::invalid_argument("velocity profile: no slices");
  for (const auto& s : slices_)
    if (!(s.hi > s.lo)) throw std::invalid_argument("velocity profile: a slice needs lo < hi");
  totals_.assign(static_cast<std::size_t>(window_.count) * slices_.size() * axis_.count, BinTotals{});
  pairs_.assign(window_.count, 0);
}

void BlockedBins::add(int block, double z, double coordinate, double value) {
  const int bin = axis_.bin_of(coordinate);
  if (bin < 0) return;
  for (std::size_t s = 0; s < slices_.size(); ++s)
    if (slices_[s].contains(z)) totals_[index(block, static_cast<int>(s), bin)].add(value);
}

std::uint64_t BlockedBins::pairs() const {
  std::uint64_t n = 0;
  for (auto p : pairs_) n += p;
  return n;
}

BinTotals BlockedBins::pooled(int slice, int bin) const {
  BinTotals t;
  for (int b = 0; b < window_.count; ++b) t.add(totals(b, slice, bin));
  return t;
}

namespace {
double reported(double v) { return std::isnan(v) ? 0.0 : v; }
}  // namespace

sfr::Profile BlockedBins::pooled_profile(int slice, const std::string& coordinate, const std::string& quantity,
                                         const BinValue& value_of) const {
  sfr::Profile p = profile(slice, {0, window_.count}, {}, coordinate, quantity, value_of);
  const int n = window_.count;
  // Per bin, prefix sums over the blocks make every left-out range O(1).
  std::vector<BinTotals> prefix(n + 1);
  std::vector<std::uint64_t> pair_prefix(n + 1, 0);
  for (int b = 0; b < n; ++b) pair_prefix[b + 1] = pair_prefix[b] + pairs_[b];
  for (int bin = 0; bin < axis_.count; ++bin) {
    double error = std::numeric_limits<double>::quiet_NaN();
    if (n >= 2) {
      for (int b = 0; b < n; ++b) {
        prefix[b + 1] = prefix[b];
        prefix[b + 1].add(totals(b, slice, bin));
      }
      const double centre = axis_.centre(bin);
      const auto without = [&](int first, int last) {
        BinTotals t = prefix[n];
        t.count -= prefix[last].count - prefix[first].count;
        t.sum -= prefix[last].sum - prefix[first].sum;
        t.sum_squares -= prefix[last].sum_squares - prefix[first].sum_squares;
        return value_of(t, pair_prefix[n] - (pair_prefix[last] - pair_prefix[first]), centre);
      };
      error = measure::blocked_jackknife(n, without).standard_error;
    }
    p.uncertainty.push_back(error);
  }
  return p;
}

sfr::Profile BlockedBins::profile(int slice, BlockRange over, BlockRange left_out, const std::string& coordinate,
                                  const std::string& quantity, const BinValue& value_of) const {
  const auto used = [&](int b) { return over.contains(b) && !left_out.contains(b); };
  sfr::Profile p;
  p.coordinate = coordinate;
  p.quantity = quantity;
  std::uint64_t used_pairs = 0;
  for (int b = 0; b < window_.count; ++b)
    if (used(b)) used_pairs += pairs_[b];
  for (int bin = 0; bin < axis_.count; ++bin) {
    BinTotals t;
    for (int b = 0; b < window_.count; ++b)
      if (used(b)) t.add(totals(b, slice, bin));
    const double centre = axis_.centre(bin);
    p.position.push_back(centre);
    p.value.push_back(reported(value_of(t, used_pairs, centre)));
    p.samples.push_back(static_cast<double>(t.count));
  }
  return p;
}

void BlockedBins::save(std::ostream& out) const {
  using namespace binary;
  put_u64(out, totals_.size());
  for (const auto& t : totals_) {
    put_u64(out, t.count);
    put_f64(out, t.sum);
    put_f64(out, t.sum_squares);
  }
  put_u64(out, pairs_.size());
  for (auto p : pairs_) put_u64(out, p);
}

void BlockedBins::load(binary::Reader& in) {
  if (in.u64() != totals_.size()) in.fail("was saved with other bins, slices or blocks");
  for (auto& t : totals_) {
    t.count = in.u64();
    t.sum = in.f64();
    t.sum_squares = in.f64();
  }
  if (in.u64() != pairs_.size()) in.fail("was saved with another number of blocks");
  for (auto& p : pairs_) p = in.u64();
}

}  // namespace sfrdem
