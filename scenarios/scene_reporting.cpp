#include "scenarios/scene_reporting.hpp"

#include <fmt/format.h>

#include <cmath>

namespace sfrdem::scenarios {

nlohmann::json value_at(const nlohmann::json& root, const std::string& pointer) {
  const nlohmann::json::json_pointer p(pointer);
  return root.contains(p) ? root[p] : nlohmann::json();
}

std::string value_with_error(double value, double error, const std::string& unit) {
  if (!std::isfinite(value)) return "not measured";
  return std::isfinite(error) ? fmt::format("{:.3g} +- {:.2g}{}", value, error, unit) : fmt::format("{:.3g}{}", value, unit);
}

}  // namespace sfrdem::scenarios
