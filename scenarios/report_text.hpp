#pragma once
// Small pieces of text that results are reported in: values as case ids and tables show them, lists,
// durations, and the cells of the Markdown tables of campaign reports (which the scenes' own report
// sections use too, scenarios/scene_reporting.hpp).
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sfrdem::scenarios {

// A value as it appears in an id or a table: numbers as JSON writes them (0.1, 1e-05), strings as
// they are, arrays joined by "-".
std::string value_text(const nlohmann::json& value);

// Appends `item` to a `separator`-separated list.
void append_item(std::string& list, const std::string& item, const std::string& separator = ", ");

// "45 s", "12 min", "2.6 h", "3.1 days"; "unknown" for a non-finite time.
std::string human_duration(double seconds);

// A table cell: the number in `format`, "-" where it is not finite.
std::string table_value(double x, const char* format = "{:.3g}");
// A table cell: "1.23 +- 0.045", the value alone without an error, "-" without a value.
std::string table_value_with_error(double x, double error);

// The header cells and the rule of a table's varied parameters: " contact.mu |" and "---|" each.
struct ParameterColumns {
  std::string header, rule;
};
ParameterColumns parameter_columns(const std::vector<std::string>& varied);
// A campaign case's (campaign.json) values of those parameters, "(base)" where it keeps the base's.
std::string parameter_cells(const nlohmann::json& kase, const std::vector<std::string>& varied);
// "interrupted: stopped at ...; continue with ..." -> "interrupted": a table keeps to the state.
std::string short_status(const nlohmann::json& kase);

}  // namespace sfrdem::scenarios
