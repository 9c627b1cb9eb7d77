#include "scenarios/comparison/uncertainty_json.hpp"

#include <cmath>

namespace sfrdem::scenarios {

void put_uncertainty(nlohmann::json& into, const std::string& key, const measure::BlockedError& e) {
  into[key] = std::isfinite(e.standard_error) ? nlohmann::json(e.standard_error) : nlohmann::json();
  into[key + "_plateau"] = e.plateau;
  into[key + "_groups"] = e.groups;
}

}  // namespace sfrdem::scenarios
