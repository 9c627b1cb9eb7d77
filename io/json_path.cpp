#include "io/json_path.hpp"

#include <algorithm>
#include <cmath>

namespace sfrdem::io {

using nlohmann::json;

const json* find_path(const json& root, const std::string& path) {
  const json* node = &root;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!node->is_object() || !node->contains(part)) return nullptr;
    node = &(*node)[part];
    if (dot == std::string::npos) return node;
    start = dot + 1;
  }
}

void set_path(json& root, const std::string& path, const json& value) {
  json* node = &root;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (dot == std::string::npos) {
      (*node)[part] = value;
      return;
    }
    if (!node->contains(part) || !(*node)[part].is_object()) (*node)[part] = json::object();
    node = &(*node)[part];
    start = dot + 1;
  }
}

double number_at(const nlohmann::json& root, const std::string& pointer) {
  const nlohmann::json::json_pointer p(pointer);
  return root.contains(p) && root[p].is_number() ? root[p].get<double>() : NAN;
}

namespace {
void collect_differences(const json& a, const json& b, const std::string& prefix, std::vector<std::string>& out) {
  if (!a.is_object() || !b.is_object()) {
    if (a != b) out.push_back(prefix.empty() ? "(the whole document)" : prefix);
    return;
  }
  // Both objects: every key of either, in the sorted order nlohmann::json keeps them in.
  for (auto it = a.begin(); it != a.end(); ++it) {
    const std::string path = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (!b.contains(it.key())) out.push_back(path);
    else collect_differences(it.value(), b[it.key()], path, out);
  }
  for (auto it = b.begin(); it != b.end(); ++it)
    if (!a.contains(it.key())) out.push_back(prefix.empty() ? it.key() : prefix + "." + it.key());
}
}  // namespace

std::vector<std::string> differing_paths(const json& a, const json& b) {
  std::vector<std::string> out;
  collect_differences(a, b, "", out);
  return out;
}

std::string differing_paths_text(const json& a, const json& b) {
  constexpr std::size_t kShown = 10;
  const std::vector<std::string> paths = differing_paths(a, b);
  std::string text;
  for (std::size_t k = 0; k < std::min(paths.size(), kShown); ++k) text += (k ? ", " : "") + paths[k];
  if (paths.size() > kShown) text += " and " + std::to_string(paths.size() - kShown) + " more";
  return text;
}

}  // namespace sfrdem::io
