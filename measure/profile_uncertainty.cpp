#include "measure/profile_uncertainty.hpp"

#include <cmath>

namespace sfrdem::measure {

BlockedError profile_quantity_error(int blocks, const ProfileWithout& profile, const ProfileQuantity& quantity) {
  const auto value_without = [&](int first, int last) { return quantity(profile(first, last)); };
  if (blocks >= 2) return blocked_jackknife(blocks, value_without);
  BlockedError e;
  e.value = value_without(0, 0);
  e.standard_error = NAN;
  return e;
}

}  // namespace sfrdem::measure
