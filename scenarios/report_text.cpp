#include "scenarios/report_text.hpp"

#include <fmt/format.h>

#include <cmath>

namespace sfrdem::scenarios {

std::string value_text(const nlohmann::json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_array()) {
    std::string out;
    for (const auto& item : value) append_item(out, value_text(item), "-");
    return out;
  }
  return value.dump();
}

void append_item(std::string& list, const std::string& item, const std::string& separator) {
  if (!list.empty()) list.append(separator);
  list.append(item);
}

std::string human_duration(double seconds) {
  if (!std::isfinite(seconds)) return "unknown";
  if (seconds < 120) return fmt::format("{:.0f} s", seconds);
  if (seconds < 7200) return fmt::format("{:.0f} min", seconds / 60);
  if (seconds < 3 * 86400) return fmt::format("{:.1f} h", seconds / 3600);
  return fmt::format("{:.1f} days", seconds / 86400);
}

std::string table_value(double x, const char* format) {
  return std::isfinite(x) ? fmt::format(fmt::runtime(format), x) : "-";
}

std::string table_value_with_error(double x, double error) {
  if (!std::isfinite(x)) return "-";
  return std::isfinite(error) ? fmt::format("{:.3g} +- {:.2g}", x, error) : fmt::format("{:.3g}", x);
}

ParameterColumns parameter_columns(const std::vector<std::string>& varied) {
  ParameterColumns c;
  for (const auto& key : varied) {
    c.header += " " + key + " |";
    c.rule += "---|";
  }
  return c;
}

std::string parameter_cells(const nlohmann::json& kase, const std::vector<std::string>& varied) {
  std::string cells;
  for (const auto& key : varied) {
    const nlohmann::json& p = kase["parameters"];
    cells.append(" ").append(p.contains(key) ? value_text(p[key]) : std::string("(base)")).append(" |");
  }
  return cells;
}

std::string short_status(const nlohmann::json& kase) {
  const std::string s = kase["status"].get<std::string>();
  return s.substr(0, s.find(':'));
}

}  // namespace sfrdem::scenarios
