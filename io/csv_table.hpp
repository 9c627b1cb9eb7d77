#pragma once
// A small CSV table built in memory and written atomically; numbers keep full precision.
#include <string>
#include <vector>

namespace sfrdem::io {

class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> columns);
  void add_row(const std::vector<double>& values);
  std::size_t rows() const { return rows_.size(); }
  std::string text() const;
  // One row as text() writes it, its newline included.
  static std::string row_text(const std::vector<double>& values);
  void write(const std::string& path) const;  // atomically
  // A table as write() wrote it ("nan" for a missing number). Throws std::runtime_error naming the
  // file when it cannot be read or a row has the wrong number of cells.
  static CsvTable read(const std::string& path);
  // Throws std::invalid_argument when the table has no such column.
  std::vector<double> column(const std::string& name) const;
  // The rows are state of a run that is checkpointed.
  void save(std::ostream& out) const;
  void load(std::istream& in);

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace sfrdem::io
