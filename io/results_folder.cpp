#include "io/results_folder.hpp"

#include "io/atomic_file.hpp"
#include "io/config.hpp"

#include "engine/cpu_path.hpp"

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>

namespace sfrdem::io {

namespace fs = std::filesystem;

namespace {
std::string now_utc() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buffer;
}
}  // namespace

void prepare_results_folder(const std::string& dir, FolderMode mode, bool force) {
  const bool exists = fs::exists(dir);
  if (mode == FolderMode::resume) {
    if (!exists || !fs::exists(fs::path(dir) / "manifest.json"))
      throw ConfigError(dir, "", "--resume needs a results folder with a manifest.json");
    return;
  }
  if (exists && !fs::is_directory(dir)) throw ConfigError(dir, "", "exists and is not a folder");
  if (exists && !fs::is_empty(dir)) {
    if (!force) {
      std::string what = "holds earlier results";
      if (fs::exists(fs::path(dir) / "manifest.json")) {
        try {
          const auto status = Manifest::read(dir).value("status", std::string("unknown"));
          what = "holds a " + std::string(status == "finished" ? "finished" : "unfinished (" + status + ")") + " run";
        } catch (const std::exception&) {
        }
      }
      throw ConfigError(dir, "", what + "; use --force to overwrite it, --resume to continue it, or --out elsewhere");
    }
    for (const auto& entry : fs::directory_iterator(dir)) fs::remove_all(entry.path());
  }
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) throw ConfigError(dir, "", "cannot make the results folder: " + error.message());
}

std::unique_ptr<FolderLock> prepare_locked_results_folder(const std::string& dir, bool force) {
  std::unique_ptr<FolderLock> lock;
  if (fs::is_directory(dir)) lock = std::make_unique<FolderLock>(dir);
  prepare_results_folder(dir, FolderMode::fresh, force);
  if (!lock) lock = std::make_unique<FolderLock>(dir);
  return lock;
}

Manifest::Manifest(std::string dir, const BuildInfo& build, const std::string& input_file,
                   const nlohmann::json& resolved)
    : dir_(std::move(dir)) {
  data_["program"] = "sfrdem";
  data_["version"] = build.version;
  data_["git_revision"] = build.git_revision;
  data_["input_file"] = input_file;
  data_["inputs"] = resolved;
  // The instruction set the step's hot loops run with (engine/cpu_path.hpp): the inputs say only what
  // was asked for, "auto" by default. One the CPU lacks is refused when the scene is built.
  if (resolved.is_object() && resolved.contains("parallel") && resolved["parallel"].contains("cpu_path")) {
    const std::string asked = resolved["parallel"]["cpu_path"].get<std::string>();
    const CpuPath path = parse_cpu_path(asked);
    data_["cpu_path"] = cpu_path_available(path) ? cpu_path_name(resolve_cpu_path(path)) : asked;
  }
  data_["started"] = now_utc();
  data_["status"] = "running";
}

void Manifest::set_status(const std::string& status) {
  data_["status"] = status;
  data_["updated"] = now_utc();
}

void Manifest::write() const {
  write_atomically((fs::path(dir_) / "manifest.json").string(), [&](std::ostream& out) { out << data_.dump(2) << "\n"; });
}

nlohmann::json Manifest::read(const std::string& dir) {
  return read_json_file((fs::path(dir) / "manifest.json").string());
}

}  // namespace sfrdem::io
