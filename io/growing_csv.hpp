#pragma once
// A CSV file that grows row by row while a run goes (thermo.csv), so that a long run can be watched
// (tail -f, a plot) before it ends. The table in memory is the run's state and goes into its
// checkpoints; open() rewrites the file from it, so the rows an interrupted run appended after its
// last checkpoint are gone once it resumes, and the file always reads as CsvTable::write writes it.
#include "io/csv_table.hpp"

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace sfrdem::io {

class GrowingCsv {
 public:
  explicit GrowingCsv(std::vector<std::string> columns) : table_(std::move(columns)) {}
  // Writes the rows so far to `path` (atomically), then appends every later row to it, flushed.
  void open(const std::string& path);
  // Throws std::runtime_error naming the file when an open file cannot take the row; the file then
  // ends at the row before it (a partly written row is cut off) and takes no more rows.
  void add_row(const std::vector<double>& values);
  const CsvTable& table() const { return table_; }
  CsvTable& table() { return table_; }  // restored from a checkpoint before open()

 private:
  CsvTable table_;
  std::string path_;
  std::ofstream file_;
  std::uintmax_t whole_bytes_ = 0;  // the file's length up to its last whole row
};

}  // namespace sfrdem::io
