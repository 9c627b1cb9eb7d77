#include "workflow/campaign/case_naming.hpp"

#include "io/config_error.hpp"

#include <cctype>
#include <map>

namespace sfrdem::workflow::campaign {

namespace {

std::string last_part(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

bool safe(char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '_' || ch == '+' || ch == '-'; }

std::string sanitized(const std::string& text) {
  std::string out;
  for (const char ch : text) out += safe(ch) ? ch : '_';
  return out;
}

}  // namespace

CaseNamer::CaseNamer(const std::vector<std::string>& keys) {
  std::map<std::string, std::set<std::string>> by_last;
  for (const auto& k : keys) by_last[last_part(k)].insert(k);
  for (const auto& [last, full] : by_last)
    if (full.size() > 1) ambiguous_.insert(last);
}

std::string CaseNamer::label(const Setting& s) const {
  const std::string last = last_part(s.key);
  return sanitized((ambiguous_.count(last) ? s.key : last) + "-" + scenarios::value_text(s.value));
}

std::string CaseNamer::id(const std::string& entry_name, const std::vector<Setting>& entry_settings,
                          const std::vector<Setting>& vary_point) const {
  std::vector<std::string> parts;
  if (!entry_name.empty()) {
    parts.push_back(entry_name);
  } else {
    for (const auto& s : entry_settings) parts.push_back(label(s));
  }
  for (const auto& s : vary_point) parts.push_back(label(s));
  std::string id;
  for (const auto& p : parts) scenarios::append_item(id, p, "_");
  return id.empty() ? "base" : id;
}

std::string describe_settings(const std::vector<Setting>& settings) {
  std::string out;
  for (const auto& s : settings) scenarios::append_item(out, s.key + " = " + scenarios::value_text(s.value));
  return out;
}

void check_case_name(const std::string& file, const std::string& where, const std::string& name) {
  bool ok = !name.empty() && name[0] != '.' && name[0] != '-';
  for (const char ch : name) ok = ok && safe(ch);
  if (!ok)
    throw io::ConfigError(file, where,
                          "'" + name + "' cannot name a case folder: use letters, digits and . _ + - (not first . or -)");
}

}  // namespace sfrdem::workflow::campaign
