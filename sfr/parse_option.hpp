#pragma once
// Reading the named options of options.hpp from text (command lines, configuration files).
#include "sfr/options.hpp"
#include "sfr/parameter_error.hpp"

#include <string_view>

namespace sfr {

// Returns the enum value spelt `text`; throws ParameterError naming EnumNames<Enum>::option and listing
// the accepted spellings otherwise.
template <class Enum>
Enum parse_option(std::string_view text) {
  for (const auto& [candidate, name] : EnumNames<Enum>::values) {
    if (name == text) return candidate;
  }
  throw ParameterError(std::string(EnumNames<Enum>::option),
                       std::string("unknown value '") + std::string(text) + "', expected one of " + allowed_values<Enum>());
}

}  // namespace sfr
