#pragma once
// A validated configuration: the input with every default resolved, read through typed accessors.
// Geometry checks that span several keys report through error(), with the same file/path/reason form.
#include "engine/vec3.hpp"
#include "io/config_error.hpp"
#include "io/schema.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

namespace sfrdem::io {

// Reads and parses a JSON file (comments allowed); a syntax error names the file, line and column, a
// number beyond a double the file, a folder is refused.
nlohmann::json read_json_file(const std::string& path);
// The same with the keys in the file's order (campaigns and studies list their cases and variants so).
nlohmann::ordered_json read_ordered_json_file(const std::string& path);

class Config {
 public:
  Config(nlohmann::json resolved, std::string file) : root_(std::move(resolved)), file_(std::move(file)) {}

  const nlohmann::json& json() const { return root_; }
  const std::string& file() const { return file_; }

  bool has(const std::string& path) const;
  bool is_null(const std::string& path) const;
  const nlohmann::json& at(const std::string& path) const;
  double number(const std::string& path) const;
  long long integer(const std::string& path) const;
  bool boolean(const std::string& path) const;
  std::string text(const std::string& path) const;
  Vec3 vector3(const std::string& path) const;
  std::array<bool, 3> flags3(const std::string& path) const;
  std::vector<double> numbers(const std::string& path) const;
  // A sub-configuration (an item of an object list, for instance), keeping the file name.
  Config child(const nlohmann::json& node) const { return Config(node, file_); }

  [[noreturn]] void error(const std::string& path, const std::string& reason) const {
    throw ConfigError(file_, path, reason);
  }

 private:
  nlohmann::json root_;
  std::string file_;
};

}  // namespace sfrdem::io
