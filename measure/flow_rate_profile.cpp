#include "measure/flow_rate_profile.hpp"

#include "measure/blocked_jackknife.hpp"
#include "measure/profile_bins.hpp"
#include "measure/profile_serialization.hpp"
#include "engine/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sfrdem {

void FlowRateSeries::record(double time, std::uint64_t removed_so_far) {
  if (!records_.empty()) {
    const Record& last = records_.back();
    if (!(time > last.time))
      throw std::invalid_argument("flow rate: record at t = " + std::to_string(time) + " is not after t = " +
                                  std::to_string(last.time));
    if (removed_so_far < last.removed)
      throw std::invalid_argument("flow rate: the cumulative removed count went down at t = " + std::to_string(time));
  }
  records_.push_back({time, removed_so_far});
}

void FlowRateSeries::record(const Simulation& simulation) { record(simulation.time(), simulation.removed_count()); }

FlowRate FlowRateSeries::rate(double t_start, double t_end) const {
  const TimeBlocks window{t_start, t_end, 1};
  window.validate("flow rate");
  std::size_t first = records_.size(), last = 0;
  for (std::size_t k = 0; k < records_.size(); ++k) {
    if (!window.contains(records_[k].time)) continue;
    first = std::min(first, k);
    last = k;
  }
  if (first == records_.size() || last == first)
    throw std::invalid_argument("flow rate: fewer than two records lie in [" + std::to_string(t_start) + ", " +
                                std::to_string(t_end) + "]");
  FlowRate out;
  out.removed = records_[last].removed - records_[first].removed;
  out.duration = records_[last].time - records_[first].time;
  out.intervals = static_cast<int>(last - first);
  // Leaving out the intervals [a, b) of the window leaves out their particles and their time.
  const auto rate_without = [&](int a, int b) {
    const Record& from = records_[first + a];
    const Record& to = records_[first + b];
    return static_cast<double>(out.removed - (to.removed - from.removed)) / (out.duration - (to.time - from.time));
  };
  out.rate = rate_without(0, 0);
  out.standard_error = NAN;
  if (out.intervals >= 2) {
    const measure::BlockedError e = measure::blocked_jackknife(out.intervals, rate_without);
    out.standard_error = e.standard_error;
    out.plateau = e.plateau;
  }
  return out;
}

namespace {
constexpr char kTag[9] = "SFRPFLOW";
constexpr std::uint32_t kVersion = 1;
}  // namespace

void FlowRateSeries::save(std::ostream& out) const {
  binary::put_tag(out, kTag);
  binary::put_u32(out, kVersion);
  binary::put_u64(out, records_.size());
  for (const auto& r : records_) {
    binary::put_f64(out, r.time);
    binary::put_u64(out, r.removed);
  }
  if (!out) throw std::runtime_error("could not write the flow-rate state");
}

void FlowRateSeries::load(std::istream& stream) {
  binary::Reader in(stream, "flow-rate state");
  in.expect_tag(kTag);
  if (const auto v = in.u32(); v != kVersion) in.fail("has format version " + std::to_string(v));
  const auto n = in.count(std::uint64_t{1} << 32);
  std::vector<Record> records;
  records.reserve(binary::reserve_for(n));
  for (std::uint64_t k = 0; k < n; ++k) {
    const double time = in.f64();
    records.push_back({time, in.u64()});
  }
  records_ = std::move(records);
}

}  // namespace sfrdem
