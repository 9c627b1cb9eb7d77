#pragma once
// Dotted paths into nested JSON objects ("contact.kn"), as configuration keys are written.
#include <nlohmann/json.hpp>

#include <string>

namespace sfrdem::io {

// The value at the path, or nullptr when a part is missing or not an object.
const nlohmann::json* find_path(const nlohmann::json& root, const std::string& path);
// Sets the value, creating (or replacing non-object) intermediate objects.
void set_path(nlohmann::json& root, const std::string& path, const nlohmann::json& value);

// The number at a JSON pointer ("/cost/wall_seconds"), or NaN when it is missing or not a number (a
// non-finite number is stored as null): for reading results that may lack a metric.
double number_at(const nlohmann::json& root, const std::string& pointer);

}  // namespace sfrdem::io
