#pragma once
// An invalid model or geometry parameter. It names the parameter (in the library's spelling, e.g.
// "phi_deg") and the reason separately, so that a command line can report its own option name and a
// configuration loader its own key.
#include <stdexcept>
#include <string>

namespace sfr {

class ParameterError : public std::invalid_argument {
 public:
  ParameterError(std::string parameter, std::string reason)
      : std::invalid_argument(parameter + ": " + reason),
        parameter_(std::move(parameter)),
        reason_(std::move(reason)) {}

  const std::string& parameter() const { return parameter_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string parameter_;
  std::string reason_;
};

// Formats a double compactly for error messages ("95", "0.25", "inf").
std::string format_number(double value);

}  // namespace sfr
