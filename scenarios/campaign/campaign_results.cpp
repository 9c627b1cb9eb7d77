#include "scenarios/campaign/campaign_results.hpp"

#include "io/json_path.hpp"
#include "io/results_folder.hpp"
#include "scenarios/campaign/replica_groups.hpp"
#include "scenarios/campaign/sfr_reference.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace sfrdem::scenarios::campaign {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A value at a JSON pointer, or null (a missing or non-finite number is stored as null in JSON).
json at(const json& j, const std::string& pointer) {
  const json::json_pointer p(pointer);
  return j.contains(p) ? j[p] : json();
}

json couette_metrics(const json& results, const json& inputs) {
  const json& c = results["comparison"];
  json m;
  m["fitted_quantity"] = at(c, "/fitted_quantity");
  m["fit_window"] = at(c, "/fit_window");
  m["half_width_dem"] = at(c, "/half_width_dem");
  m["half_width_dem_uncertainty"] = at(c, "/half_width_dem_uncertainty");
  m["half_width_dem_uncertainty_plateau"] = at(c, "/half_width_dem_uncertainty_plateau");
  m["near_wall_velocity"] = {{"dem", at(c, "/dem/near_wall_velocity/value")},
                             {"dem_uncertainty", at(c, "/dem/near_wall_velocity/uncertainty")}};
  m["transient"] = at(results, "/couette/transient");
  m["half_width_sfr"] = at(c, "/half_width_sfr");
  for (const char* q : {"linear", "angular"}) {
    const std::string dem = std::string("/dem/half_width/") + q, sfr = std::string("/sfr/half_width/") + q;
    m["half_width"][q] = {{"dem", at(c, dem + "/half_width")},
                          {"dem_uncertainty", at(c, dem + "/uncertainty")},
                          {"sfr_H1", at(c, sfr + "/H1")},
                          {"sfr_H2", at(c, sfr + "/H2")},
                          {"sfr_raw", at(c, sfr + "/raw")}};
  }
  m["log_shape_error"] = at(c, "/log_shape_error");
  m["flat_stretch"] = {{"dem", at(c, "/dem/flat_stretch")}, {"H1", at(c, "/sfr/flat_stretch/H1")},
                       {"H2", at(c, "/sfr/flat_stretch/H2")}};
  m["cell"] = {{"inner_radius", at(inputs, "/geometry/inner_radius")},
               {"outer_radius", at(inputs, "/geometry/outer_radius")},
               {"angular_velocity", at(inputs, "/shear/angular_velocity")},
               {"mu", at(inputs, "/contact/mu")},
               {"wedge_angle", at(inputs, "/geometry/wedge_angle")},
               {"mobile", at(results, "/couette/mobile")},
               {"driven", at(results, "/couette/driven")},
               {"frozen", at(results, "/couette/frozen")}};
  return m;
}

json silo_metrics(const json& results) {
  const json& c = results["comparison"];
  json m;
  for (const char* what : {"width2_slope", "width2_intercept"}) {
    const std::string w = what;
    m[w] = {{"dem", at(c, "/dem/" + w)},
            {"dem_uncertainty", at(c, "/dem/" + w + "_uncertainty")},
            {"sfr", at(c, "/sfr/" + w)},
            {"theory", at(c, "/sfr/" + w + "_theory")}};
  }
  m["heights"] = json::array();
  m["gaussian_variance_at"] = json::object();
  for (const auto& h : at(c, "/heights"))
    m["gaussian_variance_at"][fmt::format("{:g}", io::number_at(h, "/z"))] = {
        {"dem", at(h, "/gaussian_variance_dem")},
        {"dem_uncertainty", at(h, "/gaussian_variance_dem_uncertainty")},
        {"sfr", at(h, "/gaussian_variance_sfr")}};
  for (const auto& h : at(c, "/heights"))
    m["heights"].push_back({{"z", at(h, "/z")},
                            {"width2_dem", at(h, "/width2_dem")},
                            {"width2_dem_uncertainty", at(h, "/width2_dem_uncertainty")},
                            {"width2_sfr", at(h, "/width2_sfr")},
                            {"gaussian_variance_dem", at(h, "/gaussian_variance_dem")},
                            {"gaussian_variance_dem_uncertainty", at(h, "/gaussian_variance_dem_uncertainty")},
                            {"gaussian_variance_sfr", at(h, "/gaussian_variance_sfr")},
                            {"profile_error", at(h, "/profile_error")}});
  m["flow_rate"] = {{"rate", at(results, "/silo/flow_rate/rate")},
                    {"uncertainty", at(results, "/silo/flow_rate/uncertainty")}};
  return m;
}

std::string pm(double value, double error, const std::string& unit) {
  if (!std::isfinite(value)) return "not measured";
  return std::isfinite(error) ? fmt::format("{:.3g} +- {:.2g}{}", value, error, unit) : fmt::format("{:.3g}{}", value, unit);
}

}  // namespace

json case_metrics(const std::string& scenario, const json& manifest) {
  const json results = manifest.value("results", json::object());
  json m;
  if (scenario == "couette" && results.contains("comparison")) {
    m = couette_metrics(results, manifest.value("inputs", json::object()));
  } else if (scenario == "silo" && results.contains("comparison")) {
    m = silo_metrics(results);
  } else {
    m = results;
  }
  m["packing"] = results.value("packing", json());
  m["cost"] = {{"particle_steps", at(results, "/cost/particle_steps")},
               {"wall_seconds", at(results, "/cost/wall_seconds")},
               {"cpu_seconds", at(results, "/cost/cpu_seconds")},
               {"particle_steps_per_second", at(results, "/cost/particle_steps_per_second")},
               {"bytes_per_particle", at(results, "/cost/bytes_per_particle")},
               {"threads", at(results, "/cost/threads")}};
  return m;
}

std::string headline(const std::string& scenario, const json& m) {
  if (scenario == "couette") {
    const json q = at(m, "/fitted_quantity");
    const std::string quantity = q.is_string() ? q.get<std::string>() : "linear";
    return fmt::format("b = {} (DEM, {}), SFR {} (H1) / {} (H2)",
                       pm(io::number_at(m, "/half_width_dem"), io::number_at(m, "/half_width_dem_uncertainty"), " d"), quantity,
                       pm(io::number_at(m, "/half_width/" + quantity + "/sfr_H1"), NAN, " d"),
                       pm(io::number_at(m, "/half_width/" + quantity + "/sfr_H2"), NAN, " d"));
  }
  if (scenario == "silo")
    return fmt::format("W^2 slope {} (SFR {}), intercept {}; flow rate {} per tau",
                       pm(io::number_at(m, "/width2_slope/dem"), io::number_at(m, "/width2_slope/dem_uncertainty"), " d"),
                       pm(io::number_at(m, "/width2_slope/sfr"), NAN, " d"),
                       pm(io::number_at(m, "/width2_intercept/dem"), io::number_at(m, "/width2_intercept/dem_uncertainty"), " d^2"),
                       pm(io::number_at(m, "/flow_rate/rate"), io::number_at(m, "/flow_rate/uncertainty"), ""));
  return fmt::format("{:.3g} particle-steps in {}", io::number_at(m, "/cost/particle_steps"),
                     pm(io::number_at(m, "/cost/wall_seconds"), NAN, " s"));
}

std::vector<std::string> studies(const Campaign& campaign) {
  std::vector<std::string> out;
  auto varies = [&](const std::string& key) {
    return std::find(campaign.varied_keys.begin(), campaign.varied_keys.end(), key) != campaign.varied_keys.end();
  };
  if (campaign.type->name == "couette") {
    if (varies("contact.mu")) out.push_back("friction");
    if (varies("shear.angular_velocity")) out.push_back("shear_rate");
    if (varies("geometry.inner_radius") || varies("geometry.outer_radius")) out.push_back("radius");
  }
  if (campaign.type->name == "silo") out.push_back("silo_width");
  return out;
}

json collect_campaign_results(const Campaign& campaign, const CampaignLayout& layout) {
  json out;
  out["campaign"] = campaign.spec.name;
  out["description"] = campaign.spec.description;
  out["scenario"] = campaign.type->name;
  out["varied"] = campaign.varied_keys;
  out["studies"] = studies(campaign);
  out["cases"] = json::array();
  for (const auto& c : campaign.cases) {
    json entry;
    entry["id"] = c.id;
    json parameters = json::object();
    for (const auto& s : c.settings) parameters[s.key] = s.value;
    entry["parameters"] = parameters;
    entry["folder"] = CampaignLayout::case_name(c.id);
    entry["packing_from"] = c.packing_from.empty() ? json() : json(c.packing_from);
    const fs::path manifest = fs::path(layout.case_dir(c.id)) / "manifest.json";
    json m;
    if (fs::exists(manifest)) m = io::Manifest::read(layout.case_dir(c.id));
    entry["status"] = m.is_object() ? m.value("status", "unknown") : "not started";
    entry["metrics"] = entry["status"] == "finished" ? case_metrics(campaign.type->name, m) : json();
    out["cases"].push_back(entry);
  }
  const auto s = studies(campaign);
  if (std::find(s.begin(), s.end(), "friction") != s.end()) out["sfr_reference"] = couette_sfr_reference(campaign);
  out["replica_groups"] = replica_groups(campaign.type->name, out);
  if (std::find(s.begin(), s.end(), "friction") != s.end())
    out["trend"] = trend(out["replica_groups"], "contact.mu", "half_width");
  return out;
}

}  // namespace sfrdem::scenarios::campaign
