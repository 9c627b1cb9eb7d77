#pragma once
// An honest standard error for anything measured over a window of time.
//
// A run's window is kept as N fine blocks in time order (for the displacement method, one per pair
// of frames). Neighbouring blocks are correlated, so the spread of single blocks understates the
// error, often by a large factor. The blocking method (Flyvbjerg and Petersen, J. Chem. Phys. 91, 461,
// 1989) merges the blocks into ever longer contiguous groups: the estimated error grows with the group
// length until the groups outlast the correlation time, and then stays on a plateau. The plateau is
// taken at the shortest group length L that satisfies L^3 > 2 N (se_L / se_1)^4 (Lee, Conduit, Nemec,
// Lopez Rios and Drummond, Phys. Rev. E 83, 066706, 2011), where the bias left by the correlation is
// small against the statistical error itself.
//
// At every level the error is the delete-one-group jackknife, so the quantity may be any smooth
// function of the data (a half-width fitted to the pooled profile, a ratio of sums), not only a mean,
// and no fit is ever made to the few samples of one block.
#include <functional>
#include <vector>

namespace sfrdem::measure {

struct BlockingLevel {
  int group_length = 1;         // fine blocks per group (the last groups may hold one more)
  int groups = 0;
  double standard_error = 0.0;  // jackknife over the groups; NaN when a group could not be left out
};

struct BlockedError {
  double value = 0.0;           // the quantity measured on every block
  double standard_error = 0.0;  // at the chosen level; NaN when no level could be measured
  int group_length = 0;         // of the chosen level
  int groups = 0;
  // Whether the plateau criterion holds at a level with at least `min_groups` groups. When it does not,
  // the window is too short for its own correlation time: the error given (the largest at any level
  // with enough groups) is then a lower bound, and only independent replicas can say more.
  bool plateau = false;
  std::vector<BlockingLevel> levels;  // group lengths 1, 2, 4, ... down to two groups
};

// The quantity measured with the fine blocks [first, last) left out; [0, 0) leaves none out. NaN
// where it cannot be measured.
using ValueWithout = std::function<double(int first, int last)>;

// Five groups leave the error four degrees of freedom (it is then known to about 35 %): the fewest that
// still let a 40-pair window (the silo's 80 tau at frames every 2 tau) reach its plateau.
inline constexpr int kMinJackknifeGroups = 5;

// Throws std::invalid_argument for fewer than two fine blocks or min_groups < 2.
BlockedError blocked_jackknife(int fine_blocks, const ValueWithout& value_without,
                               int min_groups = kMinJackknifeGroups);

// The same for the plain mean of a series of samples (one per fine block).
BlockedError blocked_mean(const std::vector<double>& series, int min_groups = kMinJackknifeGroups);

}  // namespace sfrdem::measure
