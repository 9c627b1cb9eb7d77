#pragma once
// Replicas in a campaign: cases that differ only by their seed (a campaign that varies "seed") are
// independent runs of one physical case. Their headline numbers are combined (measure/replicas.hpp:
// the mean, its error from the runs' own errors scaled up by the Birge ratio where they scatter more,
// and the chi^2 check of those errors), and across the combined cases the campaign's trend is fitted
// with its error (the half-width against friction, db/dmu_c).
#include "scenarios/scene_reporting.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace sfrdem::workflow::campaign {

// campaign.json's "replica_groups": per group its parameters (all but the seed), its cases, and per
// headline observable of the scene the combined value. `results` is collect_campaign_results's.
nlohmann::json replica_groups(const std::vector<scenarios::ReportedObservable>& observables, const nlohmann::json& results);

// The weighted line of a combined observable against a varied parameter over the groups: slope and
// intercept with errors, chi^2, dof, Birge ratio, p. Null when fewer than two groups have a value.
nlohmann::json trend(const nlohmann::json& groups, const std::string& parameter, const std::string& observable);

}  // namespace sfrdem::workflow::campaign
