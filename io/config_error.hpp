#pragma once
// The one exception type for bad input: it names the file, the JSON path and the reason.
#include <stdexcept>
#include <string>

namespace sfrdem::io {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, std::string path, std::string reason)
      : std::runtime_error(format(file, path, reason)),
        file_(std::move(file)),
        path_(std::move(path)),
        reason_(std::move(reason)) {}
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const std::string& reason() const { return reason_; }

 private:
  static std::string format(const std::string& file, const std::string& path, const std::string& reason) {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (!path.empty()) s += ": " + path;
    return s + ": " + reason;
  }
  std::string file_, path_, reason_;
};

}  // namespace sfrdem::io
