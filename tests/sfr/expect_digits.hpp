#pragma once
// "Reproduced to the digits given": a reference printed as "1.019" or "7.7845e-1" is matched when the
// computed value rounds to it, i.e. lies within half a unit of its last printed digit.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace sfr::testing {

inline double last_digit_half_unit(const std::string& printed) {
  const auto exponent_at = printed.find_first_of("eE");
  const std::string mantissa = printed.substr(0, exponent_at);
  const int exponent = exponent_at == std::string::npos ? 0 : std::stoi(printed.substr(exponent_at + 1));
  const auto point = mantissa.find('.');
  const int decimals = point == std::string::npos ? 0 : static_cast<int>(mantissa.size() - point - 1);
  return 0.5 * std::pow(10.0, exponent - decimals);
}

inline ::testing::AssertionResult matches_digits(double computed, const std::string& printed) {
  const double reference = std::stod(printed);
  const double tolerance = last_digit_half_unit(printed) * (1.0 + 1e-9);
  if (std::abs(computed - reference) <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "computed " << computed << " does not round to " << printed
                                       << " (difference " << computed - reference << ", allowed " << tolerance << ")";
}

}  // namespace sfr::testing

#define EXPECT_DIGITS(computed, printed) EXPECT_TRUE(::sfr::testing::matches_digits((computed), (printed)))
