#include "scenarios/couette/couette_reporting.hpp"

#include "io/config.hpp"
#include "io/json_path.hpp"
#include "scenarios/comparison/run_report.hpp"
#include "scenarios/comparison/sfr_settings.hpp"
#include "scenarios/report_text.hpp"
#include "sfr/couette_prediction.hpp"
#include "sfr/parse_option.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace sfrdem::scenarios {

using nlohmann::json;

namespace {

json metrics(const json& results, const json& inputs) {
  if (!results.contains("comparison")) return results;
  const json& c = results["comparison"];
  json m;
  m["fitted_quantity"] = value_at(c, "/fitted_quantity");
  m["fit_window"] = value_at(c, "/fit_window");
  m["half_width_dem"] = value_at(c, "/half_width_dem");
  m["half_width_dem_uncertainty"] = value_at(c, "/half_width_dem_uncertainty");
  m["half_width_dem_uncertainty_plateau"] = value_at(c, "/half_width_dem_uncertainty_plateau");
  m["near_wall_velocity"] = {{"dem", value_at(c, "/dem/near_wall_velocity/value")},
                             {"dem_uncertainty", value_at(c, "/dem/near_wall_velocity/uncertainty")}};
  m["transient"] = value_at(results, "/couette/transient");
  m["half_width_sfr"] = value_at(c, "/half_width_sfr");
  for (const char* q : {"linear", "angular"}) {
    const std::string dem = std::string("/dem/half_width/") + q, sfr = std::string("/sfr/half_width/") + q;
    m["half_width"][q] = {{"dem", value_at(c, dem + "/half_width")},
                          {"dem_uncertainty", value_at(c, dem + "/uncertainty")},
                          {"sfr_H1", value_at(c, sfr + "/H1")},
                          {"sfr_H2", value_at(c, sfr + "/H2")},
                          {"sfr_raw", value_at(c, sfr + "/raw")}};
  }
  m["log_shape_error"] = value_at(c, "/log_shape_error");
  m["flat_stretch"] = {{"dem", value_at(c, "/dem/flat_stretch")}, {"H1", value_at(c, "/sfr/flat_stretch/H1")},
                       {"H2", value_at(c, "/sfr/flat_stretch/H2")}};
  m["cell"] = {{"inner_radius", value_at(inputs, "/geometry/inner_radius")},
               {"outer_radius", value_at(inputs, "/geometry/outer_radius")},
               {"angular_velocity", value_at(inputs, "/shear/angular_velocity")},
               {"mu", value_at(inputs, "/contact/mu")},
               {"wedge_angle", value_at(inputs, "/geometry/wedge_angle")},
               {"mobile", value_at(results, "/couette/mobile")},
               {"driven", value_at(results, "/couette/driven")},
               {"frozen", value_at(results, "/couette/frozen")}};
  return m;
}

std::string headline(const json& m) {
  const json q = value_at(m, "/fitted_quantity");
  const std::string quantity = q.is_string() ? q.get<std::string>() : "linear";
  return fmt::format("b = {} (DEM, {}), SFR {} (H1) / {} (H2)",
                     value_with_error(io::number_at(m, "/half_width_dem"), io::number_at(m, "/half_width_dem_uncertainty"), " d"),
                     quantity, value_with_error(io::number_at(m, "/half_width/" + quantity + "/sfr_H1"), NAN, " d"),
                     value_with_error(io::number_at(m, "/half_width/" + quantity + "/sfr_H2"), NAN, " d"));
}

std::vector<std::string> studies(const std::vector<std::string>& varied) {
  auto varies = [&](const std::string& key) { return std::find(varied.begin(), varied.end(), key) != varied.end(); };
  std::vector<std::string> out;
  if (varies("contact.mu")) out.push_back("friction");
  if (varies("shear.angular_velocity")) out.push_back("shear_rate");
  if (varies("geometry.inner_radius") || varies("geometry.outer_radius")) out.push_back("radius");
  return out;
}

void cases_section(std::ostream& md, const CampaignReportContext& context) {
  md << "## Cases\n\n";
  const ParameterColumns columns = parameter_columns(context.varied);
  md << "| case |" << columns.header
     << " status | b DEM (d) | b SFR H1 (d) | b SFR H2 (d) | shape error H1 / H2 | fit window (d) | wall time |\n";
  md << "|---|" << columns.rule << "---|---|---|---|---|---|---|\n";
  for (const auto& c : context.results["cases"]) {
    const json& m = c["metrics"];
    const std::string q = m.is_object() && m.value("fitted_quantity", json()).is_string() ? m["fitted_quantity"].get<std::string>() : "linear";
    md << "| " << c["id"].get<std::string>() << " |" << parameter_cells(c, context.varied) << " " << short_status(c)
       << " | " << table_value_with_error(io::number_at(m, "/half_width_dem"), io::number_at(m, "/half_width_dem_uncertainty"))
       << " | " << table_value(io::number_at(m, "/half_width/" + q + "/sfr_H1")) << " | "
       << table_value(io::number_at(m, "/half_width/" + q + "/sfr_H2")) << " | "
       << table_value(io::number_at(m, "/log_shape_error/H1")) << " / " << table_value(io::number_at(m, "/log_shape_error/H2"))
       << " | " << table_value(io::number_at(m, "/fit_window/0")) << " - " << table_value(io::number_at(m, "/fit_window/1"))
       << " | " << human_duration(io::number_at(m, "/cost/wall_seconds")) << " |\n";
  }
  md << "\nb is the half-width of the fit ln(v/v_w) = a - (ln 2) r / b (docs/physics/dem.md D10) to the quantity each case names "
        "(sfr.fit_quantity: linear = v_theta/v_w, angular = omega/omega_w), DEM errors by the blocked jackknife over "
        "the window's time blocks (cases/<id>/comparison.json says whether it found its plateau); SFR with the case's "
        "Ls and phi (chosen, not fitted).\n\n";
}

// The thesis's Table 6.1: b of each case against mu_c, beside the SFR's for each phi and Ls.
void friction_table(std::ostream& md, const CampaignReportContext& context) {
  auto mu_of = [&](const json& kase) -> double {
    for (const ReportedCase& c : context.cases)
      if (c.id == kase["id"]) return c.scene["contact"]["mu"].get<double>();
    return NAN;
  };
  md << "## Half-width against friction (thesis Table 6.1)\n\n";
  for (const auto& cell : context.results["sfr_reference"]) {
    md << fmt::format("Cell r_in = {} d, r_out = {} d; b fitted to {} over {} < r < {} d with {} d bins.\n\n",
                      io::number_at(cell, "/inner_radius"), io::number_at(cell, "/outer_radius"),
                      cell["fitted_quantity"] == "linear" ? "ln(v_theta/v_w)" : "ln(omega/omega_w)",
                      io::number_at(cell, "/fit_window/0"), io::number_at(cell, "/fit_window/1"), io::number_at(cell, "/bin_width"));
    std::vector<json> cases;
    for (const auto& c : context.results["cases"])
      if (std::find(cell["cases"].begin(), cell["cases"].end(), c["id"]) != cell["cases"].end()) cases.push_back(c);
    std::stable_sort(cases.begin(), cases.end(), [&](const json& a, const json& b) { return mu_of(a) < mu_of(b); });
    std::vector<json> rows3, rows4;
    for (const auto& r : cell["rows"]) (r["Ls"].get<double>() == 3.0 ? rows3 : rows4).push_back(r);
    md << "| mu_c | case | b DEM (d) | | phi (deg) | SFR Ls = 3 d, H1 | Ls = 3 d, H2 | Ls = 4 d, H1 | Ls = 4 d, H2 |\n";
    md << "|---|---|---|---|---|---|---|---|---|\n";
    const std::size_t n = std::max(cases.size(), rows3.size());
    for (std::size_t k = 0; k < n; ++k) {
      if (k < cases.size()) {
        const json& c = cases[k];
        md << "| " << table_value(mu_of(c)) << " | " << c["id"].get<std::string>() << " | "
           << table_value_with_error(io::number_at(c, "/metrics/half_width_dem"), io::number_at(c, "/metrics/half_width_dem_uncertainty"))
           << " |";
      } else {
        md << "| | | |";
      }
      if (k < rows3.size()) {
        md << " | " << io::number_at(rows3[k], "/phi") << " | " << table_value(io::number_at(rows3[k], "/H1")) << " | "
           << table_value(io::number_at(rows3[k], "/H2")) << " | "
           << (k < rows4.size() ? table_value(io::number_at(rows4[k], "/H1")) + " | " + table_value(io::number_at(rows4[k], "/H2"))
                                : "- | -")
           << " |\n";
      } else {
        md << " | | | | | |\n";
      }
    }
    md << "\n";
  }
}

void studies_section(std::ostream& md, const CampaignReportContext& context) {
  auto has = [&](const char* study) { return std::find(context.studies.begin(), context.studies.end(), study) != context.studies.end(); };
  if (has("friction")) {
    friction_table(md, context);
    context.figure(md, "half_width_friction.png", "half-width against mu_c, with the SFR values");
  }
  md << "## Profiles\n\n";
  context.figure(md, "profiles_log.png", "v/v_w of every case, semi-log");
  context.figure(md, "profiles_linear.png", "v/v_w of every case, linear");
  if (has("shear_rate")) {
    md << "## Shear rate: normalised profiles\n\nIf the flow is rate-independent (thesis Fig. 6-9), the profiles of "
          "omega/omega_w collapse onto one curve.\n\n";
    context.figure(md, "collapse.png", "omega/omega_w against r for every shear rate");
  }
  if (has("radius")) {
    md << "## Inner radius: DEM against SFR\n\nEach cell with its own SFR prediction (thesis Fig. 6-8).\n\n";
    context.figure(md, "radius_comparison.png", "DEM and SFR for every cell");
  }
}

double or_default(const io::Config& c, const std::string& key, double fallback) {
  return c.is_null(key) ? fallback : c.number(key);
}

json nan_as_null(double x) { return std::isfinite(x) ? json(x) : json(); }

}  // namespace

json couette_sfr_reference(const std::vector<ReportedCase>& cases, const std::string& campaign_file) {
  json out = json::array();
  std::map<std::string, std::size_t> cell_index;
  for (const auto& k : cases) {
    const io::Config c(k.scene, campaign_file);
    sfr::CouetteParams base;
    base.r_in = c.number("geometry.inner_radius");
    base.r_out = c.number("geometry.outer_radius");
    const sfr::FitWindow fallback = sfr::default_couette_fit_window(base.r_in, base.r_out);
    base.fit_window = {or_default(c, "measure.fit_lo", fallback.lo), or_default(c, "measure.fit_hi", fallback.hi)};
    base.sample_spacing = c.number("measure.bin_width");
    base.fit_quantity = sfr::parse_option<sfr::FitQuantity>(c.text("sfr.fit_quantity"));
    base.drift = drift_options(c);
    base.influence = influence_options(c);
    json sfr_options = k.scene["sfr"];
    for (const char* varied_here : {"Ls", "phi", "wall"}) sfr_options.erase(varied_here);
    const json cell = {{"inner_radius", base.r_in},
                       {"outer_radius", base.r_out},
                       {"fit_window", {base.fit_window.lo, base.fit_window.hi}},
                       {"bin_width", base.sample_spacing},
                       {"fitted_quantity", c.text("sfr.fit_quantity")},
                       {"sfr_options", sfr_options}};
    const auto [it, fresh] = cell_index.emplace(cell.dump(), out.size());
    if (!fresh) {
      out[it->second]["cases"].push_back(k.id);
      continue;
    }
    json entry = cell;
    entry["cases"] = json::array({k.id});
    entry["rows"] = json::array();
    for (const double Ls : {3.0, 4.0})
      for (int phi = 20; phi <= 30; phi += 2) {
        sfr::CouetteParams p = base;
        p.Ls = Ls;
        p.phi_deg = phi;
        json row = {{"phi", phi}, {"Ls", Ls}};
        try {
          const sfr::CouettePrediction prediction = sfr::couette_prediction(p);
          row["H1"] = nan_as_null(prediction.h1.fit(p.fit_quantity).half_width);
          row["H2"] = nan_as_null(prediction.h2.fit(p.fit_quantity).half_width);
        } catch (const std::exception& e) {
          row["H1"] = nullptr;
          row["H2"] = nullptr;
          row["error"] = e.what();
        }
        entry["rows"].push_back(row);
      }
    out.push_back(entry);
  }
  return out;
}

void couette_run_findings(std::ostream& md, const json& c, bool plotted) {
  const std::string q = c.value("fitted_quantity", "linear");
  auto num = [&](const std::string& pointer) { return io::number_at(c, pointer); };
  md << "Half-width b fitted to ln(" << (q == "linear" ? "v_theta/v_w" : "omega/omega_w") << ") over "
     << num("/fit_window/0") << " < r < " << num("/fit_window/1") << " d.\n\n";
  for (const char* wall : {"H1", "H2"})
    md << "* " << verdict(std::string("half-width (") + wall + ")", num("/dem/half_width/" + q + "/half_width"),
                          num("/dem/half_width/" + q + "/uncertainty"), num("/sfr/half_width/" + q + "/" + wall), " d")
       << "\n";
  md << "* profile shape over the fit window (rms of ln DEM/SFR after removing the offset): H1 "
     << num("/log_shape_error/H1") << ", H2 " << num("/log_shape_error/H2") << "\n";
  const double flat_dem = num("/dem/flat_stretch"), flat_h1 = num("/sfr/flat_stretch/H1"), flat_h2 = num("/sfr/flat_stretch/H2");
  md << "* near-wall flat stretch: DEM " << flat_dem << " d, H1 " << flat_h1 << " d, H2 " << flat_h2 << " d: "
     << (std::fabs(flat_dem - flat_h1) < std::fabs(flat_dem - flat_h2) ? "H1" : "H2") << " is closer\n\n";
  if (plotted) md << "![v/v_w on a log scale](comparison_log.png)\n\n![v/v_w on a linear scale](comparison_linear.png)\n";
}

SceneReporting couette_reporting() {
  SceneReporting r;
  r.metrics = metrics;
  r.headline = headline;
  r.observables = {{"half_width", "half-width b", "d", "/half_width_dem", "/half_width_dem_uncertainty"},
                   {"near_wall_velocity", "mean v/v_w within 2 d of the band", "", "/near_wall_velocity/dem",
                    "/near_wall_velocity/dem_uncertainty"}};
  r.particles = [](const json& m) {
    return io::number_at(m, "/cell/mobile") + io::number_at(m, "/cell/driven") + io::number_at(m, "/cell/frozen");
  };
  r.studies = studies;
  r.trends = {{"friction", "contact.mu", "half_width"}};
  r.campaign_results = [](const std::vector<ReportedCase>& cases, const std::string& file, json& results) {
    const auto& s = results["studies"];
    if (std::find(s.begin(), s.end(), "friction") != s.end()) results["sfr_reference"] = couette_sfr_reference(cases, file);
  };
  r.campaign_cases_section = cases_section;
  r.campaign_studies_section = studies_section;
  r.plot_script = kCouettePlotScript;
  r.campaign_figures = {"profiles_linear.png", "profiles_log.png", "half_width_friction.png", "collapse.png",
                        "radius_comparison.png"};
  return r;
}

}  // namespace sfrdem::scenarios
