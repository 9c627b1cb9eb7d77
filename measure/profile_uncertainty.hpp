#pragma once
// The error of a number read off a velocity profile pooled over fine time blocks (a fitted half-width,
// a mean-square width, a flux): the blocked jackknife, re-pooling the profile with each group of
// blocks left out, so that the quantity is always measured on nearly all the data, never fitted to
// the few samples of one block.
#include "measure/blocked_jackknife.hpp"
#include "sfr/profile.hpp"

#include <functional>

namespace sfrdem::measure {

// The profile pooled over every fine block but [first, last); [0, 0) leaves none out.
using ProfileWithout = std::function<sfr::Profile(int first, int last)>;
using ProfileQuantity = std::function<double(const sfr::Profile&)>;

// With fewer than two blocks the value comes without an error (NaN).
BlockedError profile_quantity_error(int blocks, const ProfileWithout& profile, const ProfileQuantity& quantity);

}  // namespace sfrdem::measure
