#pragma once
// The comparison's human side: PNG plots (by the scene's matplotlib script) and a short
// report.md that embeds them and says in one line each what agrees and what does not.
#include <nlohmann/json.hpp>

#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace sfrdem::scenarios {

// report.md of one run of `scene`: a title, the SFR options of `comparison`, then the scene's own
// findings (`findings` writes them; `plotted` says whether its `plot_script`, called with
// "run DIR", made the figures they may embed).
void write_run_report(const std::string& dir, const std::string& scene, const std::string& plot_script,
                      const nlohmann::json& comparison, const std::function<void(std::ostream& md, bool plotted)>& findings);

// Runs a plot script (python3 + matplotlib; `script` relative to scripts_dir(), as
// "couette/plot_couette.py") with `arguments` and then the `folder` it plots, each passed as it is
// (no shell reads them). Returns false, with a warning, when it cannot: plots are a convenience,
// never a reason to fail a run. A script that fails leaves what it printed in folder/plots.log, and
// the warning gives its last line (most often the reason: "No module named 'matplotlib'"). The script
// finds the Python package (sfrdem.plotting) in share/sfrdem/python beside scripts_dir().
bool run_plot_script(const std::string& script, const std::vector<std::string>& arguments, const std::string& folder);
// The folder of the plot scripts (share/sfrdem/scripts under the prefix or beside the program, or
// SFRDEM_SCRIPTS).
std::string scripts_dir();

// One-line verdicts: "agrees" within two combined standard errors, else by how much and how many.
std::string verdict(const std::string& what, double dem, double dem_error, double sfr, const std::string& unit);

}  // namespace sfrdem::scenarios
