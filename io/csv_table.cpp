#include "io/csv_table.hpp"

#include "measure/profile_serialization.hpp"
#include "io/atomic_file.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace sfrdem::io {

CsvTable::CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {}

void CsvTable::add_row(const std::vector<double>& values) {
  if (values.size() != columns_.size()) throw std::logic_error("CSV row has the wrong number of columns");
  rows_.push_back(values);
}

std::string CsvTable::text() const {
  std::ostringstream s;
  s.precision(12);
  for (std::size_t c = 0; c < columns_.size(); ++c) s << (c ? "," : "") << columns_[c];
  s << "\n";
  for (const auto& row : rows_) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c) s << ",";
      if (std::isfinite(row[c])) s << row[c];
      else s << "nan";
    }
    s << "\n";
  }
  return s.str();
}

void CsvTable::write(const std::string& path) const {
  write_atomically(path, [&](std::ostream& out) { out << text(); });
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
