#include "scenarios/silo/silo_reporting.hpp"

#include "io/json_path.hpp"
#include "scenarios/comparison/run_report.hpp"
#include "scenarios/report_text.hpp"

#include <fmt/format.h>

#include <cmath>

namespace sfrdem::scenarios {

using nlohmann::json;

namespace {

json metrics(const json& results, const json& /*inputs*/) {
  if (!results.contains("comparison")) return results;
  const json& c = results["comparison"];
  json m;
  for (const char* what : {"width2_slope", "width2_intercept"}) {
    const std::string w = what;
    m[w] = {{"dem", value_at(c, "/dem/" + w)},
            {"dem_uncertainty", value_at(c, "/dem/" + w + "_uncertainty")},
            {"sfr", value_at(c, "/sfr/" + w)},
            {"theory", value_at(c, "/sfr/" + w + "_theory")}};
  }
  m["heights"] = json::array();
  m["gaussian_variance_at"] = json::object();
  for (const auto& h : value_at(c, "/heights"))
    m["gaussian_variance_at"][fmt::format("{:g}", io::number_at(h, "/z"))] = {
        {"dem", value_at(h, "/gaussian_variance_dem")},
        {"dem_uncertainty", value_at(h, "/gaussian_variance_dem_uncertainty")},
        {"sfr", value_at(h, "/gaussian_variance_sfr")}};
  for (const auto& h : value_at(c, "/heights"))
    m["heights"].push_back({{"z", value_at(h, "/z")},
                            {"width2_dem", value_at(h, "/width2_dem")},
                            {"width2_dem_uncertainty", value_at(h, "/width2_dem_uncertainty")},
                            {"width2_sfr", value_at(h, "/width2_sfr")},
                            {"gaussian_variance_dem", value_at(h, "/gaussian_variance_dem")},
                            {"gaussian_variance_dem_uncertainty", value_at(h, "/gaussian_variance_dem_uncertainty")},
                            {"gaussian_variance_sfr", value_at(h, "/gaussian_variance_sfr")},
                            {"profile_error", value_at(h, "/profile_error")}});
  m["flow_rate"] = {{"rate", value_at(results, "/silo/flow_rate/rate")},
                    {"uncertainty", value_at(results, "/silo/flow_rate/uncertainty")}};
  return m;
}

std::string headline(const json& m) {
  return fmt::format(
      "W^2 slope {} (SFR {}), intercept {}; flow rate {} per tau",
      value_with_error(io::number_at(m, "/width2_slope/dem"), io::number_at(m, "/width2_slope/dem_uncertainty"), " d"),
      value_with_error(io::number_at(m, "/width2_slope/sfr"), NAN, " d"),
      value_with_error(io::number_at(m, "/width2_intercept/dem"), io::number_at(m, "/width2_intercept/dem_uncertainty"), " d^2"),
      value_with_error(io::number_at(m, "/flow_rate/rate"), io::number_at(m, "/flow_rate/uncertainty"), ""));
}

void cases_section(std::ostream& md, const CampaignReportContext& context) {
  md << "## W^2 against height: slope and intercept\n\n";
  const ParameterColumns columns = parameter_columns(context.varied);
  md << "| case |" << columns.header
     << " status | slope DEM (d) | slope SFR | slope theory | intercept DEM (d^2) | intercept SFR | intercept theory |"
        " flow rate (1/tau) |\n";
  md << "|---|" << columns.rule << "---|---|---|---|---|---|---|---|\n";
  for (const auto& c : context.results["cases"]) {
    const json& m = c["metrics"];
    md << "| " << c["id"].get<std::string>() << " |" << parameter_cells(c, context.varied) << " " << short_status(c)
       << " | " << table_value_with_error(io::number_at(m, "/width2_slope/dem"), io::number_at(m, "/width2_slope/dem_uncertainty"))
       << " | " << table_value(io::number_at(m, "/width2_slope/sfr")) << " | " << table_value(io::number_at(m, "/width2_slope/theory"))
       << " | "
       << table_value_with_error(io::number_at(m, "/width2_intercept/dem"), io::number_at(m, "/width2_intercept/dem_uncertainty"))
       << " | " << table_value(io::number_at(m, "/width2_intercept/sfr")) << " | "
       << table_value(io::number_at(m, "/width2_intercept/theory")) << " | "
       << table_value_with_error(io::number_at(m, "/flow_rate/rate"), io::number_at(m, "/flow_rate/uncertainty")) << " |\n";
  }
  md << "\nW^2(z) is the mean-square width of the downward-velocity profile at height z; the SFR predicts a line of "
        "slope Ls (2b) whose intercept only the finite orifice shifts (docs/physics/dem.md §4.5).\n\n";
}

}  // namespace

void silo_run_findings(std::ostream& md, const json& c, const json& results, bool plotted) {
  auto num = [&](const std::string& pointer) { return io::number_at(c, pointer); };
  md << "* " << verdict("W^2 slope", num("/dem/width2_slope"), num("/dem/width2_slope_uncertainty"), num("/sfr/width2_slope"), " d")
     << "\n";
  md << "* " << verdict("W^2 intercept", num("/dem/width2_intercept"), num("/dem/width2_intercept_uncertainty"),
                        num("/sfr/width2_intercept"), " d^2")
     << "\n";
  // A width not measured is null (json.value() would throw on it): number_at reads it as NaN.
  for (const auto& h : c["heights"])
    md << "* z = " << io::number_at(h, "/z") << " d: "
       << verdict("W^2", io::number_at(h, "/width2_dem"), io::number_at(h, "/width2_dem_uncertainty"),
                  io::number_at(h, "/width2_sfr"), " d^2")
       << "; unit-flux profile differs by " << io::number_at(h, "/profile_error") << " of the SFR peak (rms)\n";
  md << "* flow rate (DEM): " << io::number_at(results, "/silo/flow_rate/rate") << " +- "
     << io::number_at(results, "/silo/flow_rate/uncertainty") << " per tau\n\n";
  if (plotted) md << "![v_z(x) with the SFR curves](comparison_profiles.png)\n\n![W^2 against z](comparison_width2.png)\n";
}

SceneReporting silo_reporting() {
  SceneReporting r;
  r.metrics = metrics;
  r.headline = headline;
  r.observables = {
      {"width2_slope", "W^2(z) slope", "d", "/width2_slope/dem", "/width2_slope/dem_uncertainty"},
      {"width2_intercept", "W^2(z) intercept", "d^2", "/width2_intercept/dem", "/width2_intercept/dem_uncertainty"},
      {"flow_rate", "flow rate", "1/tau", "/flow_rate/rate", "/flow_rate/uncertainty"},
      {"gaussian_variance_10", "Gaussian variance at z = 10 d", "d^2", "/gaussian_variance_at/10/dem",
       "/gaussian_variance_at/10/dem_uncertainty"},
      {"gaussian_variance_30", "Gaussian variance at z = 30 d", "d^2", "/gaussian_variance_at/30/dem",
       "/gaussian_variance_at/30/dem_uncertainty"}};
  r.particles = [](const json& m) { return io::number_at(m, "/packing/particles"); };
  r.studies = [](const std::vector<std::string>&) { return std::vector<std::string>{"silo_width"}; };
  r.campaign_cases_section = cases_section;
  r.campaign_studies_section = [](std::ostream& md, const CampaignReportContext& context) {
    context.figure(md, "width2.png", "W^2 against z for every case, with the SFR lines");
  };
  r.plot_script = kSiloPlotScript;
  r.campaign_figures = {"width2.png"};
  return r;
}

}  // namespace sfrdem::scenarios
