#include "scenarios/comparison/run_report.hpp"

#include "io/atomic_file.hpp"
#include "io/child_process.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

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

namespace {
std::string last_line(const std::string& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  return last;
}
}  // namespace

bool run_plot_script(const std::string& script, const std::vector<std::string>& arguments, const std::string& folder) {
  const std::string path = (fs::path(scripts_dir()) / script).string();
  const std::string log = (fs::path(folder) / "plots.log").string();
  std::error_code ignored;
  fs::remove(log, ignored);  // an older failure's: it would not describe these figures
  if (!fs::exists(path)) {
    spdlog::warn("plots skipped: {} not found", path);
    return false;
  }
  // Debian's interpreter, where apt puts matplotlib, even when another python3 comes first on PATH.
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  std::vector<std::string> args{path};
  args.insert(args.end(), arguments.begin(), arguments.end());
  args.push_back(folder);
  // The scripts import the Python package (sfrdem.plotting) from its copy beside them
  // (share/sfrdem/python), ahead of any other on the user's path.
  fs::path scripts = scripts_dir();
  if (!scripts.has_filename()) scripts = scripts.parent_path();  // given with a trailing slash
  std::string python_path = "PYTHONPATH=" + (scripts.parent_path() / "python").string();
  if (const char* inherited = std::getenv("PYTHONPATH"); inherited && *inherited) python_path.append(":").append(inherited);
  int status = -1;
  try {
    status = io::wait_for_child(io::start_child({python, args, log, /*append_log=*/false, {python_path}}));
  } catch (const std::runtime_error& e) {
    spdlog::warn("plots skipped: {}", e.what());
    return false;
  }
  if (status != 0) {
    const std::string reason = last_line(log);
    spdlog::warn("plots skipped: {} failed{}; its output is in {} (plots need python3 with matplotlib: Debian "
                 "python3-matplotlib)",
                 script, reason.empty() ? "" : ": " + reason, log);
    return false;
  }
  fs::remove(log, ignored);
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

void write_run_report(const std::string& dir, const std::string& scene, const std::string& plot_script,
                      const nlohmann::json& comparison, const std::function<void(std::ostream& md, bool plotted)>& findings) {
  const bool plotted = run_plot_script(plot_script, {"run"}, dir);
  std::ostringstream md;
  md.precision(4);
  md << "# " << scene << " run: DEM against the Stochastic Flow Rule\n\n";
  md << "SFR options: `" << comparison["sfr_options"].dump() << "` (Ls and phi chosen, not fitted).\n\n";
  findings(md, plotted);
  if (!plotted) md << "(Plots were not made: python3 with matplotlib is needed.)\n";
  io::write_atomically((fs::path(dir) / "report.md").string(), [&](std::ostream& o) { o << md.str(); });
}

}  // namespace sfrdem::scenarios
