#pragma once
// Dotted paths into nested JSON objects ("contact.kn"), as configuration keys are written.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sfrdem::io {

// The value at the path, or nullptr when a part is missing or not an object.
const nlohmann::json* find_path(const nlohmann::json& root, const std::string& path);
// Sets the value, creating (or replacing non-object) intermediate objects.
void set_path(nlohmann::json& root, const std::string& path, const nlohmann::json& value);

// The dotted paths at which two documents differ (a key in one only, or another value), in order:
// "contact.mu, time.dt". Arrays that differ are named whole ("measure.heights").
std::vector<std::string> differing_paths(const nlohmann::json& a, const nlohmann::json& b);
// The same as one line for messages: the first ten, then how many more.
std::string differing_paths_text(const nlohmann::json& a, const nlohmann::json& b);

// The number at a JSON pointer ("/cost/wall_seconds"), or NaN when it is missing or not a number (a
// non-finite number is stored as null): for reading results that may lack a metric.
double number_at(const nlohmann::json& root, const std::string& pointer);

}  // namespace sfrdem::io
