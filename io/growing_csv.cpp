#include "io/growing_csv.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace sfrdem::io {

void GrowingCsv::open(const std::string& path) {
  table_.write(path);
  file_.close();
  file_.clear();
  file_.open(path, std::ios::app);
  if (!file_) throw std::runtime_error(path + ": cannot be opened to append rows: " + std::strerror(errno));
  path_ = path;
  whole_bytes_ = std::filesystem::file_size(path);
}

void GrowingCsv::add_row(const std::vector<double>& values) {
  table_.add_row(values);
  if (!file_.is_open()) return;
  const std::string row = CsvTable::row_text(values);
  file_ << row << std::flush;
  if (file_) {
    whole_bytes_ += row.size();
    return;
  }
  // A full disk can take part of the row: cut the file back to its last whole row, so that it stays
  // a table every reader trusts (a resumed run writes it again from its checkpoint anyway).
  const std::string why = std::strerror(errno);
  file_.close();
  std::error_code ignored;
  std::filesystem::resize_file(path_, whole_bytes_, ignored);
  throw std::runtime_error(path_ + ": cannot append a row (" + why + "); the rows before it are kept");
}

}  // namespace sfrdem::io
