#include "scenarios/comparison/run_report.hpp"

#include "io/atomic_file.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace sfrdem::scenarios {

namespace fs = std::filesystem;

// $SFRDEM_SCRIPTS, else share/sfrdem/scripts beside the program: <prefix>/share/... for an installed
// sfrdem (<prefix>/bin/sfrdem), <build>/share/... in a build folder (the build copies the scripts
// there; a test program in <build>/tests finds them as an installed one does). No source path is
// compiled in, so a moved or installed program still plots.
std::string scripts_dir() {
  if (const char* env = std::getenv("SFRDEM_SCRIPTS")) return env;
  std::error_code error;
  const fs::path here = fs::read_symlink("/proc/self/exe", error).parent_path();
  const fs::path installed = (here / ".." / "share" / "sfrdem" / "scripts").lexically_normal();
  const fs::path beside = here / "share" / "sfrdem" / "scripts";
  return (fs::is_directory(installed) || !fs::is_directory(beside) ? installed : beside).string();
}

bool run_plot_script(const std::string& script, const std::string& arguments) {
  const std::string path = (fs::path(scripts_dir()) / script).string();
  if (!fs::exists(path)) {
    spdlog::warn("plots skipped: {} not found", path);
    return false;
  }
  // Debian's interpreter, where apt puts matplotlib, even when another python3 comes first on PATH.
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string command = python + " '" + path + "' " + arguments + " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  if (status != 0) {
    spdlog::warn("plots skipped: {} failed (needs python3 and matplotlib: Debian python3-matplotlib)", script);
    return false;
  }
  return true;
}

std::string verdict(const std::string& what, double dem, double dem_error, double sfr, const std::string& unit) {
  std::ostringstream s;
  s.precision(3);
  s << what << ": DEM " << dem;
  if (std::isfinite(dem_error)) s << " +- " << dem_error;
  s << unit << ", SFR " << sfr << unit;
  if (!std::isfinite(dem) || !std::isfinite(sfr)) return s.str() + " (not measured)";
  const double diff = dem - sfr;
  const double sigmas = std::isfinite(dem_error) && dem_error > 0 ? std::fabs(diff) / dem_error : INFINITY;
  if (sigmas <= 2.0) {
    s << ": agree (within " << sigmas << " standard errors)";
  } else {
    s << ": differ, DEM " << (diff > 0 ? "higher" : "lower") << " by " << 100.0 * std::fabs(diff) / std::fabs(sfr)
      << " %";
    if (std::isfinite(sigmas)) s << " (" << sigmas << " standard errors)";
  }
  return s.str();
}

namespace {

double num(const nlohmann::json& j, const std::string& pointer) {
  const auto p = nlohmann::json::json_pointer(pointer);
  return j.contains(p) && j[p].is_number() ? j[p].get<double>() : NAN;
}

}  // namespace

void write_run_report(const std::string& dir, const std::string& scene, const nlohmann::json& c,
                      const nlohmann::json& results) {
  const bool plotted = run_plot_script("comparison/plot_run.py", "'" + dir + "' " + scene);
  std::ostringstream md;
  md.precision(4);
  md << "# " << scene << " run: DEM against the Stochastic Flow Rule\n\n";
  md << "SFR options: `" << c["sfr_options"].dump() << "` (Ls and phi chosen, not fitted).\n\n";
  if (scene == "couette") {
    const std::string q = c.value("fitted_quantity", "linear");
    md << "Half-width b fitted to ln(" << (q == "linear" ? "v_theta/v_w" : "omega/omega_w") << ") over "
       << num(c, "/fit_window/0") << " < r < " << num(c, "/fit_window/1") << " d.\n\n";
    md << "* " << verdict("half-width (H1)", num(c, "/dem/half_width/" + q + "/half_width"),
                          num(c, "/dem/half_width/" + q + "/uncertainty"), num(c, "/sfr/half_width/" + q + "/H1"), " d")
       << "\n";
    md << "* " << verdict("half-width (H2)", num(c, "/dem/half_width/" + q + "/half_width"),
                          num(c, "/dem/half_width/" + q + "/uncertainty"), num(c, "/sfr/half_width/" + q + "/H2"), " d")
       << "\n";
    md << "* profile shape over the fit window (rms of ln DEM/SFR after removing the offset): H1 "
       << num(c, "/log_shape_error/H1") << ", H2 " << num(c, "/log_shape_error/H2") << "\n";
    const double flat_dem = num(c, "/dem/flat_stretch"), flat_h1 = num(c, "/sfr/flat_stretch/H1"),
                 flat_h2 = num(c, "/sfr/flat_stretch/H2");
    md << "* near-wall flat stretch: DEM " << flat_dem << " d, H1 " << flat_h1 << " d, H2 " << flat_h2 << " d: "
       << (std::fabs(flat_dem - flat_h1) < std::fabs(flat_dem - flat_h2) ? "H1" : "H2") << " is closer\n\n";
    if (plotted)
      md << "![v/v_w on a log scale](comparison_log.png)\n\n![v/v_w on a linear scale](comparison_linear.png)\n";
  } else {
    md << "* " << verdict("W^2 slope", num(c, "/dem/width2_slope"), num(c, "/dem/width2_slope_uncertainty"),
                          num(c, "/sfr/width2_slope"), " d")
       << "\n";
    md << "* " << verdict("W^2 intercept", num(c, "/dem/width2_intercept"), num(c, "/dem/width2_intercept_uncertainty"),
                          num(c, "/sfr/width2_intercept"), " d^2")
       << "\n";
    for (const auto& h : c["heights"])
      md << "* z = " << h["z"].get<double>() << " d: "
         << verdict("W^2", h.value("width2_dem", NAN), h.value("width2_dem_uncertainty", NAN), h.value("width2_sfr", NAN), " d^2")
         << "; unit-flux profile differs by " << h.value("profile_error", NAN) << " of the SFR peak (rms)\n";
    md << "* flow rate (DEM): " << num(results, "/silo/flow_rate/rate") << " +- "
       << num(results, "/silo/flow_rate/uncertainty") << " per tau\n\n";
    if (plotted) md << "![v_z(x) with the SFR curves](comparison_profiles.png)\n\n![W^2 against z](comparison_width2.png)\n";
  }
  if (!plotted) md << "(Plots were not made: python3 with matplotlib is needed.)\n";
  io::write_atomically((fs::path(dir) / "report.md").string(), [&](std::ostream& o) { o << md.str(); });
}

}  // namespace sfrdem::scenarios
