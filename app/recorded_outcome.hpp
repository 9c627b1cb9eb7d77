#pragma once
// The life of a command that writes a results folder: it says what it starts (on the terminal and in
// the folder's run.log), its manifest and run.log say how the work ended ("finished", "interrupted:
// ...; continue with --resume DIR" or "failed: ..."), and the folder is named on standard output. A
// finished run's manifest also holds its metrics (scenarios/scene_reporting.hpp's run_metrics).
#include "io/results_folder.hpp"
#include "io/run_log.hpp"
#include "scenarios/run/interrupt.hpp"
#include "scenarios/scene_reporting.hpp"

#include <spdlog/spdlog.h>

#include <functional>
#include <iostream>
#include <optional>
#include <string>

namespace sfrdem::app {

inline void run_recording_outcome(io::Manifest& manifest, const scenarios::SceneReporting& reporting, const std::string& out,
                                  const std::string& starting, const std::function<void()>& work) {
  std::optional<io::RunLog> log;
  // The terminal hears of an interruption or a failure from main(), on stderr; run.log here.
  const auto end = [&](spdlog::level::level_enum level, const std::string& status) {
    manifest.set_status(status);
    manifest.write();
    if (log) log->note(level, out + ": " + status);
  };
  try {
    log.emplace(out);
    spdlog::info("{}", starting);
    work();
    manifest.data()["metrics"] = scenarios::run_metrics(reporting, manifest.data());
  } catch (const scenarios::Interrupted& e) {
    end(spdlog::level::warn, "interrupted: " + std::string(e.what()) + "; continue with --resume " + out);
    throw;
  } catch (const std::exception& e) {
    end(spdlog::level::err, std::string("failed: ") + e.what());
    throw;
  }
  end(spdlog::level::info, "finished");
  std::cout << "results in " << out << "\n";
}

}  // namespace sfrdem::app
