#pragma once
// Dotted paths into nested JSON objects ("contact.kn"), as configuration keys are written.
#include <nlohmann/json.hpp>

#include <string>

namespace sfrdem::io {

// The value at the path, or nullptr when a part is missing or not an object.
const nlohmann::json* find_path(const nlohmann::json& root, const std::string& path);
// Sets the value, creating (or replacing non-object) intermediate objects.
void set_path(nlohmann::json& root, const std::string& path, const nlohmann::json& value);

}  // namespace sfrdem::io
