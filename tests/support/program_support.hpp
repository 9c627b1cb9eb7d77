#pragma once
// Helpers of the tests that run the sfrdem program (SFRDEM_BINARY) in the foreground or start it in
// the background to signal it, with the scenes they run it on (scene_fixtures.hpp's quick_silo, a case
// in about a second) and files written into a fresh folder.
#include "scene_fixtures.hpp"
#include "scene_runner.hpp"

#include "io/child_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace sfrdem::testing {

inline std::string write_json_file(const std::string& dir, const std::string& name, const nlohmann::json& content) {
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name;
  std::ofstream(path) << content.dump(2) << "\n";
  return path;
}

// Starts `program args...` as io::start_child does for sweeps and plots (its own process group, ended
// with this test), with its output in `log` (truncated) and `extra` ("NAME=value") in its
// environment. The plots need python3 and take a second per run, so the campaign tests leave them out
// (SFRDEM_SCRIPTS pointing nowhere) and check the tables; only the child sees that.
inline pid_t start_program(const std::string& program, const std::vector<std::string>& args, const std::string& log,
                           const std::vector<std::string>& extra = {}) {
  std::vector<std::string> environment{"SFRDEM_SCRIPTS=/nonexistent-sfrdem-scripts"};
  environment.insert(environment.end(), extra.begin(), extra.end());
  return io::start_child({program, args, log, /*append_log=*/false, environment});
}

inline pid_t start_sfrdem(const std::vector<std::string>& args, const std::string& log) {
  return start_program(SFRDEM_BINARY, args, log);
}

inline int wait_for_exit(pid_t pid) { return io::wait_for_child(pid); }

struct ProgramResult {
  int exit_code;
  std::string output;  // stdout and stderr together
};

inline ProgramResult run_program(const std::string& program, const std::vector<std::string>& args,
                                 const std::vector<std::string>& extra_environment = {}) {
  const std::string log =
      (std::filesystem::temp_directory_path() / ("sfrdem-campaign-test-" + std::to_string(::getpid()) + ".log")).string();
  const int code = wait_for_exit(start_program(program, args, log, extra_environment));
  ProgramResult r{code, read_text(log)};
  std::filesystem::remove(log);
  return r;
}

inline ProgramResult run_sfrdem(const std::vector<std::string>& args) { return run_program(SFRDEM_BINARY, args); }

// Polls `condition` every `interval` seconds (a condition that starts a program wants a longer one).
inline bool wait_until(const std::function<bool()>& condition, double seconds, double interval = 0.02) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::duration<double>(interval));
  }
  return condition();
}

inline nlohmann::json read_json(const std::string& path) { return nlohmann::json::parse(read_text(path)); }

}  // namespace sfrdem::testing
