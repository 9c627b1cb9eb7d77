#include "scenarios/campaign/campaign_report.hpp"

#include "io/atomic_file.hpp"
#include "io/json_path.hpp"
#include "scenarios/campaign/campaign_cost.hpp"
#include "scenarios/campaign/campaign_results.hpp"
#include "scenarios/campaign/case_naming.hpp"
#include "scenarios/comparison/run_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace sfrdem::scenarios::campaign {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string value(double x, const char* format = "{:.3g}") {
  return std::isfinite(x) ? fmt::format(fmt::runtime(format), x) : "-";
}

std::string pm(double x, double e) {
  if (!std::isfinite(x)) return "-";
  return std::isfinite(e) ? fmt::format("{:.3g} +- {:.2g}", x, e) : fmt::format("{:.3g}", x);
}

std::string joined(const std::vector<std::string>& list) {
  std::string out;
  for (const auto& s : list) append_item(out, s);
  return out;
}

// "interrupted: stopped at ...; continue with ..." -> "interrupted": the table keeps to the state.
std::string short_status(const json& kase) {
  const std::string s = kase["status"].get<std::string>();
  return s.substr(0, s.find(':'));
}

bool has(const std::vector<std::string>& list, const std::string& s) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

std::string parameter_cells(const json& kase, const std::vector<std::string>& varied) {
  std::string cells;
  for (const auto& key : varied) {
    const json& p = kase["parameters"];
    cells.append(" ").append(p.contains(key) ? value_text(p[key]) : std::string("(base)")).append(" |");
  }
  return cells;
}

std::string parameter_header(const std::vector<std::string>& varied) {
  std::string head, rule;
  for (const auto& key : varied) {
    head += " " + key + " |";
    rule += "---|";
  }
  return head + "\n" + rule;
}

void couette_cases(std::ostringstream& md, const json& results, const std::vector<std::string>& varied) {
  md << "## Cases\n\n";
  const std::string header = parameter_header(varied);
  const auto nl = header.find('\n');
  md << "| case |" << header.substr(0, nl)
     << " status | b DEM (d) | b SFR H1 (d) | b SFR H2 (d) | shape error H1 / H2 | fit window (d) | wall time |\n";
  md << "|---|" << header.substr(nl + 1) << "---|---|---|---|---|---|---|\n";
  for (const auto& c : results["cases"]) {
    const json& m = c["metrics"];
    const std::string q = m.is_object() && m.value("fitted_quantity", json()).is_string() ? m["fitted_quantity"].get<std::string>() : "linear";
    md << "| " << c["id"].get<std::string>() << " |" << parameter_cells(c, varied) << " " << short_status(c)
       << " | " << pm(io::number_at(m, "/half_width_dem"), io::number_at(m, "/half_width_dem_uncertainty")) << " | "
       << value(io::number_at(m, "/half_width/" + q + "/sfr_H1")) << " | " << value(io::number_at(m, "/half_width/" + q + "/sfr_H2"))
       << " | " << value(io::number_at(m, "/log_shape_error/H1")) << " / " << value(io::number_at(m, "/log_shape_error/H2")) << " | "
       << value(io::number_at(m, "/fit_window/0")) << " - " << value(io::number_at(m, "/fit_window/1")) << " | "
       << human_duration(io::number_at(m, "/cost/wall_seconds")) << " |\n";
  }
  md << "\nb is the half-width of the fit ln(v/v_w) = a - (ln 2) r / b (docs/physics/dem.md D10) to the quantity each case names "
        "(sfr.fit_quantity: linear = v_theta/v_w, angular = omega/omega_w), DEM errors by the blocked jackknife over "
        "the window's time blocks (cases/<id>/comparison.json says whether it found its plateau); SFR with the case's "
        "Ls and phi (chosen, not fitted).\n\n";
}

void friction_table(std::ostringstream& md, const json& results, const Campaign& campaign) {
  auto mu_of = [&](const json& kase) {
    const CampaignCase* c = campaign.find(kase["id"].get<std::string>());
    return c ? c->scene["contact"]["mu"].get<double>() : NAN;
  };
  md << "## Half-width against friction (thesis Table 6.1)\n\n";
  for (const auto& cell : results["sfr_reference"]) {
    md << fmt::format("Cell r_in = {} d, r_out = {} d; b fitted to {} over {} < r < {} d with {} d bins.\n\n",
                      io::number_at(cell, "/inner_radius"), io::number_at(cell, "/outer_radius"),
                      cell["fitted_quantity"] == "linear" ? "ln(v_theta/v_w)" : "ln(omega/omega_w)",
                      io::number_at(cell, "/fit_window/0"), io::number_at(cell, "/fit_window/1"), io::number_at(cell, "/bin_width"));
    std::vector<json> cases;
    for (const auto& c : results["cases"])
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
        md << "| " << value(mu_of(c)) << " | "
           << c["id"].get<std::string>() << " | " << pm(io::number_at(c, "/metrics/half_width_dem"), io::number_at(c, "/metrics/half_width_dem_uncertainty")) << " |";
      } else {
        md << "| | | |";
      }
      if (k < rows3.size()) {
        md << " | " << io::number_at(rows3[k], "/phi") << " | " << value(io::number_at(rows3[k], "/H1")) << " | "
           << value(io::number_at(rows3[k], "/H2")) << " | "
           << (k < rows4.size() ? value(io::number_at(rows4[k], "/H1")) + " | " + value(io::number_at(rows4[k], "/H2")) : "- | -")
           << " |\n";
      } else {
        md << " | | | | | |\n";
      }
    }
    md << "\n";
  }
}

void silo_table(std::ostringstream& md, const json& results, const std::vector<std::string>& varied) {
  md << "## W^2 against height: slope and intercept\n\n";
  const std::string header = parameter_header(varied);
  const auto nl = header.find('\n');
  md << "| case |" << header.substr(0, nl)
     << " status | slope DEM (d) | slope SFR | slope theory | intercept DEM (d^2) | intercept SFR | intercept theory |"
        " flow rate (1/tau) |\n";
  md << "|---|" << header.substr(nl + 1) << "---|---|---|---|---|---|---|---|\n";
  for (const auto& c : results["cases"]) {
    const json& m = c["metrics"];
    md << "| " << c["id"].get<std::string>() << " |" << parameter_cells(c, varied) << " " << short_status(c)
       << " | " << pm(io::number_at(m, "/width2_slope/dem"), io::number_at(m, "/width2_slope/dem_uncertainty")) << " | "
       << value(io::number_at(m, "/width2_slope/sfr")) << " | " << value(io::number_at(m, "/width2_slope/theory")) << " | "
       << pm(io::number_at(m, "/width2_intercept/dem"), io::number_at(m, "/width2_intercept/dem_uncertainty")) << " | "
       << value(io::number_at(m, "/width2_intercept/sfr")) << " | " << value(io::number_at(m, "/width2_intercept/theory")) << " | "
       << pm(io::number_at(m, "/flow_rate/rate"), io::number_at(m, "/flow_rate/uncertainty")) << " |\n";
  }
  md << "\nW^2(z) is the mean-square width of the downward-velocity profile at height z; the SFR predicts a line of "
        "slope Ls (2b) whose intercept only the finite orifice shifts (docs/physics/dem.md §4.5).\n\n";
}

void generic_table(std::ostringstream& md, const json& results, const std::vector<std::string>& varied) {
  md << "## Cases\n\n";
  const std::string header = parameter_header(varied);
  const auto nl = header.find('\n');
  md << "| case |" << header.substr(0, nl) << " status | particle-steps | wall time |\n";
  md << "|---|" << header.substr(nl + 1) << "---|---|---|\n";
  for (const auto& c : results["cases"])
    md << "| " << c["id"].get<std::string>() << " |" << parameter_cells(c, varied) << " " << short_status(c)
       << " | " << value(io::number_at(c, "/metrics/cost/particle_steps")) << " | "
       << human_duration(io::number_at(c, "/metrics/cost/wall_seconds")) << " |\n";
  md << "\n";
}

// The replicas of each physical case combined, and the campaign's trend, where there are any.
void replicas_section(std::ostringstream& md, const json& results) {
  const json& groups = results.value("replica_groups", json::array());
  bool replicated = false;
  for (const auto& g : groups) replicated = replicated || g["cases"].size() > 1;
  const json& trend = results.value("trend", json());
  if (!replicated && trend.is_null()) return;
  if (replicated) {
    md << "## Replicas combined\n\nCases that differ only by their seed are independent runs of one case. Each "
          "value is their mean; its error is that of the runs' own (blocked-jackknife) errors, scaled up by the Birge "
          "ratio sqrt(chi^2 / (R - 1)) where the replicas scatter more than those errors allow; p is the chance of a "
          "scatter at least this large if the errors are right (small p: the runs' errors are too small).\n\n";
    std::vector<std::string> names;
    if (!groups.empty())
      for (const auto& [name, _] : groups[0]["observables"].items()) names.push_back(name);
    md << "| parameters | cases |";
    for (const auto& n : names) md << " " << n << " | Birge, p |";
    md << "\n|---|---|";
    for (std::size_t k = 0; k < names.size(); ++k) md << "---|---|";
    md << "\n";
    for (const auto& g : groups) {
      std::string parameters;
      for (const auto& [key, v] : g["parameters"].items()) append_item(parameters, key + " = " + value_text(v));
      md << "| " << (parameters.empty() ? "(base)" : parameters) << " | " << g["cases"].size() << " |";
      for (const auto& n : names) {
        const json& o = g["observables"][n];
        md << " " << pm(io::number_at(o, "/value"), io::number_at(o, "/uncertainty")) << " | "
           << value(io::number_at(o, "/birge_ratio"), "{:.2f}") << ", " << value(io::number_at(o, "/consistency_p"), "{:.2f}")
           << " |";
      }
      md << "\n";
    }
    md << "\n";
  }
  if (!trend.is_null())
    md << fmt::format("**Trend**: d({})/d({}) = {} (weighted line through {} cases; chi^2 = {:.2f} for {} degrees of "
                      "freedom, p = {:.2f}; the error is scaled up by the Birge ratio {:.2f} where above 1).\n\n",
                      trend["observable"].get<std::string>(), trend["parameter"].get<std::string>(),
                      pm(io::number_at(trend, "/slope"), io::number_at(trend, "/slope_uncertainty")),
                      trend["points"].get<int>(), io::number_at(trend, "/chi2"), trend["dof"].get<int>(),
                      io::number_at(trend, "/consistency_p"), io::number_at(trend, "/birge_ratio"));
}

void figure(std::ostringstream& md, const CampaignLayout& layout, const std::string& file, const std::string& caption) {
  if (fs::exists(fs::path(layout.root) / file)) md << "![" << caption << "](" << file << ")\n\n";
}

}  // namespace

json write_campaign_report(const Campaign& campaign, const CampaignLayout& layout) {
  const json results = collect_campaign_results(campaign, layout);
  const std::string json_file = (fs::path(layout.root) / "campaign.json").string();
  io::write_atomically(json_file, [&](std::ostream& o) { o << results.dump(2) << "\n"; });
  // Old figures would describe older results.
  for (const char* png : {"profiles_linear.png", "profiles_log.png", "half_width_friction.png", "collapse.png",
                          "radius_comparison.png", "width2.png"})
    fs::remove(fs::path(layout.root) / png);
  const bool plotted = run_plot_script("campaign/plot_campaign.py", "'" + layout.root + "'");

  const auto s = studies(campaign);
  std::size_t finished = 0;
  for (const auto& c : results["cases"]) finished += c["status"] == "finished" ? 1 : 0;
  std::ostringstream md;
  md << "# Campaign " << campaign.spec.name << "\n\n";
  if (!campaign.spec.description.empty()) md << campaign.spec.description << "\n\n";
  md << fmt::format("Scene `{}`, {} case{} ({} finished); varied: {}. Each case's own comparison is in "
                    "cases/<id>/report.md, its scene in scenes/<id>.json. All numbers: campaign.json.\n\n",
                    campaign.type->name, campaign.cases.size(), campaign.cases.size() == 1 ? "" : "s", finished,
                    campaign.varied_keys.empty() ? std::string("nothing") : joined(campaign.varied_keys));
  if (campaign.type->name == "couette") {
    couette_cases(md, results, campaign.varied_keys);
    replicas_section(md, results);
    if (has(s, "friction")) {
      friction_table(md, results, campaign);
      figure(md, layout, "half_width_friction.png", "half-width against mu_c, with the SFR values");
    }
    md << "## Profiles\n\n";
    figure(md, layout, "profiles_log.png", "v/v_w of every case, semi-log");
    figure(md, layout, "profiles_linear.png", "v/v_w of every case, linear");
    if (has(s, "shear_rate")) {
      md << "## Shear rate: normalised profiles\n\nIf the flow is rate-independent (thesis Fig. 6-9), the profiles of "
            "omega/omega_w collapse onto one curve.\n\n";
      figure(md, layout, "collapse.png", "omega/omega_w against r for every shear rate");
    }
    if (has(s, "radius")) {
      md << "## Inner radius: DEM against SFR\n\nEach cell with its own SFR prediction (thesis Fig. 6-8).\n\n";
      figure(md, layout, "radius_comparison.png", "DEM and SFR for every cell");
    }
  } else if (campaign.type->name == "silo") {
    silo_table(md, results, campaign.varied_keys);
    replicas_section(md, results);
    figure(md, layout, "width2.png", "W^2 against z for every case, with the SFR lines");
  } else {
    generic_table(md, results, campaign.varied_keys);
  }
  if (!plotted) md << "(Figures were not made: python3 with matplotlib is needed.)\n";
  io::write_atomically((fs::path(layout.root) / "report.md").string(), [&](std::ostream& o) { o << md.str(); });
  return results;
}

}  // namespace sfrdem::scenarios::campaign
