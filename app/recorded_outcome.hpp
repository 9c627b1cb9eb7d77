#pragma once
// The end of a command that writes a results folder: its manifest says how the work ended
// ("finished", "interrupted: ...; continue with --resume DIR" or "failed: ..."), and the folder is
// named on standard output.
#include "io/results_folder.hpp"
#include "scenarios/run/interrupt.hpp"

#include <functional>
#include <iostream>
#include <string>

namespace sfrdem::app {

inline void run_recording_outcome(io::Manifest& manifest, const std::string& out, const std::function<void()>& work) {
  try {
    work();
  } catch (const scenarios::Interrupted& e) {
    manifest.set_status("interrupted: " + std::string(e.what()) + "; continue with --resume " + out);
    manifest.write();
    throw;
  } catch (const std::exception& e) {
    manifest.set_status(std::string("failed: ") + e.what());
    manifest.write();
    throw;
  }
  manifest.set_status("finished");
  manifest.write();
  std::cout << "results in " << out << "\n";
}

}  // namespace sfrdem::app
