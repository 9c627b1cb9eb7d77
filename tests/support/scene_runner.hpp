#pragma once
// Runs a scene from JSON in-process into a fresh folder, as `sfrdem run` does.
#include "io/results_folder.hpp"
#include "scenarios/scenario.hpp"
#include "text_file.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace sfrdem::testing {

inline std::string fresh_folder(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("sfrdem-test-" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  return dir.string();
}

struct SceneOutcome {
  std::string dir;
  nlohmann::json manifest;
};

// The ThreadSanitizer pass of tools/run-tests.sh runs every in-process scene on at least
// SFRDEM_TEST_THREADS threads of the runtime SFRDEM_TEST_RUNTIME names (tbb or openmp), so that the
// scenes' walls, drives, insertions and deletions run threaded under it; a test's results do not
// depend on either (the Determinism tests), so each test still asserts what it asserts (a test that
// compares a run on 1 thread with one on 2 then compares 2 with 2).
inline int scene_threads(int asked) {
  const char* least = std::getenv("SFRDEM_TEST_THREADS");
  return least ? std::max(asked, std::stoi(least)) : asked;  // std::stoi: a malformed value throws
}

inline nlohmann::json on_test_runtime(nlohmann::json input) {
  if (const char* runtime = std::getenv("SFRDEM_TEST_RUNTIME")) input["parallel"]["runtime"] = runtime;
  return input;
}

inline SceneOutcome run_scene(const nlohmann::json& input, const std::string& dir, double stop_at = INFINITY,
                              bool resume = false, int threads = 1) {
  threads = scene_threads(threads);
  auto scene = scenarios::load_scene(on_test_runtime(input), "test-scene.json");
  if (!resume) io::prepare_results_folder(dir, io::FolderMode::fresh, true);
  scenarios::RunOptions options;
  options.output_dir = dir;
  options.threads = threads;
  options.resume = resume;
  options.stop_at = stop_at;
  io::Manifest manifest(dir, {"test", "test"}, "test-scene.json", scene.config.json());
  scene.scenario->run(options, manifest);
  manifest.set_status("finished");  // as `sfrdem run` does (which also records the run's metrics)
  manifest.write();
  return {dir, manifest.data()};
}

// Rows of a CSV file (header skipped), as numbers.
inline std::vector<std::vector<double>> read_csv(const std::string& path) {
  std::vector<std::vector<double>> rows;
  std::istringstream text(read_text(path));
  std::string line;
  std::getline(text, line);
  while (std::getline(text, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(cell == "nan" ? NAN : std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace sfrdem::testing
