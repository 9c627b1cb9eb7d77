#include "workflow/campaign/replica_groups.hpp"

#include "io/json_path.hpp"
#include "measure/replicas.hpp"
#include "measure/weighted_line.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace sfrdem::workflow::campaign {

using nlohmann::json;

namespace {

json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(); }

json combined(const std::vector<double>& values, const std::vector<double>& errors) {
  try {
    const measure::ReplicaEstimate e = measure::combine_replicas(values, errors);
    return {{"value", e.mean},
            {"uncertainty", e.standard_error},
            {"replicas", e.replicas},
            {"within_error", e.within_error},
            {"scatter_error", number_or_null(e.scatter_error)},
            {"birge_ratio", e.birge_ratio},
            {"consistency_p", e.consistency_p}};
  } catch (const std::invalid_argument&) {
    return json();
  }
}

}  // namespace

json replica_groups(const std::vector<scenarios::ReportedObservable>& observables, const json& results) {
  json groups = json::array();
  for (const auto& kase : results["cases"]) {
    json parameters = kase["parameters"];
    parameters.erase("seed");
    auto group = std::find_if(groups.begin(), groups.end(), [&](const json& g) { return g["parameters"] == parameters; });
    if (group == groups.end()) {
      groups.push_back({{"parameters", parameters}, {"cases", json::array()}});
      group = groups.end() - 1;
    }
    (*group)["cases"].push_back(kase["id"]);
  }
  for (auto& group : groups) {
    for (const scenarios::ReportedObservable& o : observables) {
      std::vector<double> values, errors;
      for (const auto& kase : results["cases"])
        if (kase["status"] == "finished" &&
            std::find(group["cases"].begin(), group["cases"].end(), kase["id"]) != group["cases"].end()) {
          values.push_back(io::number_at(kase["metrics"], o.value));
          errors.push_back(io::number_at(kase["metrics"], o.error));
        }
      group["observables"][o.key] = combined(values, errors);
    }
  }
  return groups;
}

json trend(const json& groups, const std::string& parameter, const std::string& observable) {
  std::vector<double> x, y, sigma;
  for (const auto& g : groups) {
    const json::json_pointer p("/observables/" + observable);
    if (!g["parameters"].contains(parameter) || !g.contains(p) || g[p].is_null()) continue;
    x.push_back(g["parameters"][parameter].get<double>());
    y.push_back(io::number_at(g[p], "/value"));
    sigma.push_back(io::number_at(g[p], "/uncertainty"));
  }
  try {
    const measure::WeightedLineFit f = measure::fit_weighted_line(x, y, sigma);
    return {{"parameter", parameter}, {"observable", observable}, {"slope", f.slope},
            {"slope_uncertainty", f.slope_error}, {"intercept", f.intercept}, {"intercept_uncertainty", f.intercept_error},
            {"chi2", f.chi2}, {"dof", f.dof}, {"birge_ratio", f.birge_ratio}, {"consistency_p", f.consistency_p},
            {"points", f.points}};
  } catch (const std::invalid_argument&) {
    return json();
  }
}

}  // namespace sfrdem::workflow::campaign
