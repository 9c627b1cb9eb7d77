#include "engine/profile_bins.hpp"

#include "engine/profile_serialization.hpp"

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

BlockEstimate estimate_from_blocks(std::span<const double> per_block) {
  BlockEstimate e;
  e.blocks = static_cast<int>(per_block.size());
  if (per_block.empty()) {
    e.mean = e.standard_error = std::numeric_limits<double>::quiet_NaN();
    return e;
  }
  double sum = 0.0;
  for (double v : per_block) sum += v;
  e.mean = sum / e.blocks;
  if (e.blocks < 2) {
    e.standard_error = std::numeric_limits<double>::quiet_NaN();
    return e;
  }
  double squares = 0.0;
  for (double v : per_block) squares += (v - e.mean) * (v - e.mean);
  e.standard_error = std::sqrt(squares / (e.blocks - 1) / e.blocks);
  return e;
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
  sfr::Profile p;
  p.coordinate = coordinate;
  p.quantity = quantity;
  const std::uint64_t all_pairs = pairs();
  std::vector<double> per_block;
  for (int bin = 0; bin < axis_.count; ++bin) {
    const double centre = axis_.centre(bin);
    const BinTotals t = pooled(slice, bin);
    per_block.clear();
    for (int b = 0; b < window_.count; ++b) {
      const double v = value_of(totals(b, slice, bin), pairs_[b], centre);
      if (!std::isnan(v)) per_block.push_back(v);
    }
    p.position.push_back(centre);
    p.value.push_back(reported(value_of(t, all_pairs, centre)));
    p.uncertainty.push_back(per_block.size() >= 2 ? estimate_from_blocks(per_block).standard_error
                                                  : std::numeric_limits<double>::quiet_NaN());
    p.samples.push_back(static_cast<double>(t.count));
  }
  return p;
}

sfr::Profile BlockedBins::block_profile(int block, int slice, const std::string& coordinate,
                                        const std::string& quantity, const BinValue& value_of) const {
  sfr::Profile p;
  p.coordinate = coordinate;
  p.quantity = quantity;
  for (int bin = 0; bin < axis_.count; ++bin) {
    const double centre = axis_.centre(bin);
    const BinTotals& t = totals(block, slice, bin);
    p.position.push_back(centre);
    p.value.push_back(reported(value_of(t, pairs_[block], centre)));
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
