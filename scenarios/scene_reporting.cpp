#include "scenarios/scene_reporting.hpp"

#include <fmt/format.h>

#include <cmath>

namespace sfrdem::scenarios {

nlohmann::json value_at(const nlohmann::json& root, const std::string& pointer) {
  const nlohmann::json::json_pointer p(pointer);
  return root.contains(p) ? root[p] : nlohmann::json();
}

nlohmann::json run_metrics(const SceneReporting& reporting, const nlohmann::json& manifest) {
  const nlohmann::json results = manifest.value("results", nlohmann::json::object());
  nlohmann::json m = reporting.metrics ? reporting.metrics(results, manifest.value("inputs", nlohmann::json::object())) : results;
  m["packing"] = results.value("packing", nlohmann::json());
  nlohmann::json& cost = m["cost"] = nlohmann::json::object();
  for (const char* key : {"particle_steps", "wall_seconds", "cpu_seconds", "particle_steps_per_second", "bytes_per_particle", "threads"})
    cost[key] = value_at(results, std::string("/cost/") + key);
  return m;
}

std::string value_with_error(double value, double error, const std::string& unit) {
  if (!std::isfinite(value)) return "not measured";
  return std::isfinite(error) ? fmt::format("{:.3g} +- {:.2g}{}", value, error, unit) : fmt::format("{:.3g}{}", value, unit);
}

}  // namespace sfrdem::scenarios
