// sfrdem: the command-line program. Sub-commands register themselves (app/command.hpp).
#include "app/command.hpp"
#include "app/git_revision.hpp"
#include "engine/cpu_path.hpp"
#include "engine/health_check.hpp"
#include "io/config_error.hpp"
#include "scenarios/comparison/run_report.hpp"
#include "scenarios/run/interrupt.hpp"

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sys/prctl.h>

namespace sfrdem::app {
std::vector<Command>& registered_commands() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace sfrdem::app

int main(int argc, char** argv) {
  // A campaign starts its cases through /proc/self/exe (case_processes.cpp), which the kernel would
  // name "exe": the name argv[0] gives is what ps, pgrep and top users look for.
  if (argc > 0) ::prctl(PR_SET_NAME, std::filesystem::path(argv[0]).filename().c_str());
  CLI::App program{"sfrdem: discrete-element simulation of dense granular flow, and Stochastic Flow Rule predictions"};
  // The version names the CPU path a run takes here by default (parallel.cpu_path "auto"), and where
  // the program finds its plot scripts.
  std::string paths;
  for (const sfrdem::CpuPath p : sfrdem::available_cpu_paths())
    paths += std::string(paths.empty() ? "" : ", ") + sfrdem::cpu_path_name(p);
  const char* path = sfrdem::cpu_path_name(sfrdem::resolve_cpu_path(sfrdem::CpuPath::automatic));
  program.set_version_flag("--version", std::string("sfrdem ") + SFRDEM_VERSION + " (" + sfrdem::app::git_revision() +
                                            ")\ncpu path: " + path + " (this build and CPU have " + paths +
                                            ")\nplot scripts: " + sfrdem::scenarios::scripts_dir());
  program.require_subcommand(1);
  // The level is shown ("warning: ...", as compilers say it), coloured on a terminal.
  spdlog::set_pattern("[%H:%M:%S] %^%l%$: %v");
  for (const auto& command : sfrdem::app::registered_commands()) command.add_to(program);
  try {
    program.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = program.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const sfrdem::io::ConfigError& e) {
    std::cerr << "sfrdem: error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "sfrdem: error: " << e.what() << "\n";
    return 2;
  } catch (const sfrdem::scenarios::Interrupted& e) {
    std::cerr << "sfrdem: " << e.what() << "; a checkpoint was written\n";
    return 130;
  } catch (const sfrdem::PhysicsFailure& e) {
    std::cerr << "sfrdem: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "sfrdem: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
