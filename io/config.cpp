#include "io/config.hpp"

#include "io/json_path.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace sfrdem::io {

using nlohmann::json;

namespace {

// The file's JSON (comments allowed), or a ConfigError naming it: where the syntax breaks, or what
// the parser could not hold (a number beyond a double's range).
template <class Json>
Json parse_json_file(const std::string& path) {
  if (std::filesystem::is_directory(path)) throw ConfigError(path, "", "is a folder, not a JSON file");
  std::ifstream in(path);
  if (!in) throw ConfigError(path, "", "cannot open the file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  try {
    return Json::parse(text, nullptr, true, /*ignore_comments=*/true);
  } catch (const json::parse_error& e) {
    // Turn the byte offset into a line and column.
    std::size_t line = 1, column = 1;
    for (std::size_t k = 0; k + 1 < e.byte && k < text.size(); ++k) {
      if (text[k] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    std::string what = e.what();
    const auto colon = what.rfind(": ");
    if (colon != std::string::npos) what = what.substr(colon + 2);
    throw ConfigError(path, "", "malformed JSON at line " + std::to_string(line) + ", column " +
                                    std::to_string(column) + ": " + what);
  } catch (const json::exception& e) {
    std::string what = e.what();
    const auto bracket = what.find("] ");
    if (bracket != std::string::npos) what = what.substr(bracket + 2);
    throw ConfigError(path, "", "malformed JSON: " + what);
  }
}

}  // namespace

json read_json_file(const std::string& path) { return parse_json_file<json>(path); }

nlohmann::ordered_json read_ordered_json_file(const std::string& path) {
  return parse_json_file<nlohmann::ordered_json>(path);
}

const nlohmann::json& Config::at(const std::string& path) const {
  const nlohmann::json* node = find_path(root_, path);
  if (!node) throw ConfigError(file_, path, "missing (internal: key not declared)");
  return *node;
}

bool Config::has(const std::string& path) const { return find_path(root_, path) != nullptr; }

bool Config::is_null(const std::string& path) const { return at(path).is_null(); }
double Config::number(const std::string& path) const { return at(path).get<double>(); }
long long Config::integer(const std::string& path) const { return at(path).get<long long>(); }
bool Config::boolean(const std::string& path) const { return at(path).get<bool>(); }
std::string Config::text(const std::string& path) const { return at(path).get<std::string>(); }

Vec3 Config::vector3(const std::string& path) const {
  const nlohmann::json& v = at(path);
  return Vec3(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
}

std::array<bool, 3> Config::flags3(const std::string& path) const {
  const nlohmann::json& v = at(path);
  return {v[0].get<bool>(), v[1].get<bool>(), v[2].get<bool>()};
}

std::vector<double> Config::numbers(const std::string& path) const { return at(path).get<std::vector<double>>(); }

}  // namespace sfrdem::io
