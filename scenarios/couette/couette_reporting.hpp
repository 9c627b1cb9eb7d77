#pragma once
// What a Couette run tells campaigns and studies (scenarios/scene_reporting.hpp): the half-widths,
// the near-wall velocity and the cell, and a friction sweep's SFR table (thesis Table 6.1) and trend.
#include "scenarios/scene_reporting.hpp"

namespace sfrdem::scenarios {

// Its figures, run and campaign (scenarios/couette/plot_couette.py).
inline constexpr const char* kCouettePlotScript = "couette/plot_couette.py";

SceneReporting couette_reporting();

// A run's report.md findings (scenarios/comparison/run_report.hpp): the half-width against the SFR's
// under both wall hypotheses, the profile's shape, the near-wall flat stretch, and the figures.
void couette_run_findings(std::ostream& md, const nlohmann::json& comparison, bool plotted);

// The SFR half-widths the thesis sets beside its friction sweep: phi = 20, 22, ..., 30 degrees for
// Ls = 3 d and 4 d, both wall hypotheses, for each distinct cell of the cases (radii, bins, fit
// window, fitted quantity and SFR model options); the SFR does not depend on the contact friction,
// so one table serves every case of a cell. One entry per cell: {inner_radius, outer_radius,
// fit_window, bin_width, fitted_quantity, sfr_options, cases, rows: [{phi, Ls, H1, H2}]}.
nlohmann::json couette_sfr_reference(const std::vector<ReportedCase>& cases, const std::string& campaign_file);

}  // namespace sfrdem::scenarios
