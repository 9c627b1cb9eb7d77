#include "io/csv_table.hpp"

#include "measure/profile_serialization.hpp"
#include "io/atomic_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace sfrdem::io {

CsvTable::CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {}

void CsvTable::add_row(const std::vector<double>& values) {
  if (values.size() != columns_.size()) throw std::logic_error("CSV row has the wrong number of columns");
  rows_.push_back(values);
}

namespace {
// max_digits10 (17): every number reads back as the very double written, so that a run measured
// again from its files (the silo's flow_rate.csv) gives the numbers the run gave.
void write_row(std::ostream& s, const std::vector<double>& row) {
  s.precision(std::numeric_limits<double>::max_digits10);
  for (std::size_t c = 0; c < row.size(); ++c) {
    if (c) s << ",";
    if (std::isfinite(row[c])) s << row[c];
    else s << "nan";
  }
  s << "\n";
}
}  // namespace

std::string CsvTable::row_text(const std::vector<double>& values) {
  std::ostringstream s;
  write_row(s, values);
  return s.str();
}

std::string CsvTable::text() const {
  std::ostringstream s;
  for (std::size_t c = 0; c < columns_.size(); ++c) s << (c ? "," : "") << columns_[c];
  s << "\n";
  for (const auto& row : rows_) write_row(s, row);
  return s.str();
}

void CsvTable::write(const std::string& path) const {
  write_atomically(path, [&](std::ostream& out) { out << text(); });
}

CsvTable CsvTable::read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": is empty");
  std::vector<std::string> columns;
  std::stringstream header(line);
  for (std::string c; std::getline(header, c, ',');) columns.push_back(c);
  CsvTable table(columns);
  for (int row = 2; std::getline(in, line); ++row) {
    if (line.empty()) continue;
    std::vector<double> values;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) {
      char* end = nullptr;
      values.push_back(std::strtod(c.c_str(), &end));
      if (c.empty() || *end != '\0') throw std::runtime_error(path + ": line " + std::to_string(row) + ": '" + c + "' is not a number");
    }
    if (values.size() != columns.size())
      throw std::runtime_error(path + ": line " + std::to_string(row) + " has " + std::to_string(values.size()) +
                               " cells, not " + std::to_string(columns.size()));
    table.rows_.push_back(values);
  }
  return table;
}

std::vector<double> CsvTable::column(const std::string& name) const {
  const auto it = std::find(columns_.begin(), columns_.end(), name);
  if (it == columns_.end()) throw std::invalid_argument("the table has no column '" + name + "'");
  std::vector<double> out;
  for (const auto& row : rows_) out.push_back(row[it - columns_.begin()]);
  return out;
}

void CsvTable::save(std::ostream& out) const {
  binary::put_u64(out, rows_.size());
  for (const auto& row : rows_)
    for (double v : row) binary::put_f64(out, v);
}

void CsvTable::load(std::istream& in) {
  binary::Reader reader(in, "checkpoint (table)");
  rows_.assign(reader.count(std::uint64_t{1} << 32), std::vector<double>(columns_.size()));
  for (auto& row : rows_)
    for (double& v : row) v = reader.f64();
}

}  // namespace sfrdem::io
