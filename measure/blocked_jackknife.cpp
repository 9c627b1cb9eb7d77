#include "measure/blocked_jackknife.hpp"

#include <cmath>
#include <stdexcept>

namespace sfrdem::measure {

namespace {

// Delete-one-group jackknife with `groups` contiguous groups covering all fine blocks.
double jackknife_error(int fine_blocks, int groups, const ValueWithout& value_without) {
  std::vector<double> left_out(groups);
  double mean = 0.0;
  for (int g = 0; g < groups; ++g) {
    const int first = static_cast<int>(static_cast<long long>(g) * fine_blocks / groups);
    const int last = static_cast<int>(static_cast<long long>(g + 1) * fine_blocks / groups);
    left_out[g] = value_without(first, last);
    if (!std::isfinite(left_out[g])) return NAN;
    mean += left_out[g] / groups;
  }
  double spread = 0.0;
  for (const double v : left_out) spread += (v - mean) * (v - mean);
  return std::sqrt(spread * (groups - 1) / groups);
}

}  // namespace

BlockedError blocked_jackknife(int fine_blocks, const ValueWithout& value_without, int min_groups) {
  if (fine_blocks < 2) throw std::invalid_argument("blocked jackknife: needs at least two blocks");
  if (min_groups < 2) throw std::invalid_argument("blocked jackknife: min_groups must be at least 2");
  BlockedError out;
  out.value = value_without(0, 0);
  out.standard_error = NAN;
  for (int length = 1; fine_blocks / length >= 2; length *= 2) {
    const int groups = fine_blocks / length;
    out.levels.push_back({length, groups, jackknife_error(fine_blocks, groups, value_without)});
  }
  const double se1 = out.levels.front().standard_error;
  const BlockingLevel* chosen = nullptr;
  if (std::isfinite(se1)) {
    for (const BlockingLevel& level : out.levels) {
      if (level.groups < min_groups) break;
      if (!std::isfinite(level.standard_error)) continue;
      const double ratio = se1 > 0.0 ? level.standard_error / se1 : 1.0;
      if (std::pow(level.group_length, 3.0) > 2.0 * fine_blocks * std::pow(ratio, 4.0)) {
        chosen = &level;
        out.plateau = true;
        break;
      }
    }
  }
  if (!chosen) {
    // No plateau: the largest error among the levels that still have enough groups (a lower bound).
    for (const BlockingLevel& level : out.levels) {
      if (level.groups < min_groups) break;
      if (std::isfinite(level.standard_error) && (!chosen || level.standard_error > chosen->standard_error))
        chosen = &level;
    }
  }
  // Fewer blocks than min_groups in all: the finest level is all there is.
  if (!chosen && std::isfinite(out.levels.front().standard_error)) chosen = &out.levels.front();
  if (chosen) {
    out.standard_error = chosen->standard_error;
    out.group_length = chosen->group_length;
    out.groups = chosen->groups;
  }
  return out;
}

BlockedError blocked_mean(const std::vector<double>& series, int min_groups) {
  std::vector<double> prefix(series.size() + 1, 0.0);
  for (std::size_t i = 0; i < series.size(); ++i) prefix[i + 1] = prefix[i] + series[i];
  const int n = static_cast<int>(series.size());
  return blocked_jackknife(
      n, [&](int first, int last) { return (prefix[n] - (prefix[last] - prefix[first])) / (n - (last - first)); },
      min_groups);
}

}  // namespace sfrdem::measure
