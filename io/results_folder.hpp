#pragma once
// A run's results folder and its manifest.json: the inputs with defaults resolved, version, git
// revision, status and timings. A finished folder is never overwritten without `force`.
#include "io/folder_lock.hpp"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>

namespace sfrdem::io {

struct BuildInfo {
  std::string version;
  std::string git_revision;
};

enum class FolderMode { fresh, resume };

// Creates `dir` for a fresh run, or checks it for a resumed one. Refuses (ConfigError naming the
// folder) to reuse a folder that holds results unless `force`; `force` empties it first.
void prepare_results_folder(const std::string& dir, FolderMode mode, bool force);

// The same for a fresh run of this process, under its lock, held until the returned object goes: a
// folder that exists is locked before `force` may empty it, so that no command clears the folder of
// a live run.
std::unique_ptr<FolderLock> prepare_locked_results_folder(const std::string& dir, bool force);

class Manifest {
 public:
  Manifest(std::string dir, const BuildInfo& build, const std::string& input_file, const nlohmann::json& resolved);
  nlohmann::json& data() { return data_; }
  void set_status(const std::string& status);  // "running", "finished", "failed: ..."
  void write() const;                           // atomically, to dir/manifest.json
  static nlohmann::json read(const std::string& dir);

 private:
  std::string dir_;
  nlohmann::json data_;
};

}  // namespace sfrdem::io
