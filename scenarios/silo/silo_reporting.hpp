#pragma once
// What a silo run tells campaigns and studies (scenarios/scene_reporting.hpp): the W^2(z) line, the
// widths per height and the flow rate.
#include "scenarios/scene_reporting.hpp"

namespace sfrdem::scenarios {

// Its figures, run and campaign (scenarios/silo/plot_silo.py).
inline constexpr const char* kSiloPlotScript = "silo/plot_silo.py";

SceneReporting silo_reporting();

// A run's report.md findings (scenarios/comparison/run_report.hpp): W^2(z)'s slope and intercept and
// the widths per height against the SFR's, the flow rate, and the figures.
void silo_run_findings(std::ostream& md, const nlohmann::json& comparison, const nlohmann::json& results, bool plotted);

}  // namespace sfrdem::scenarios
