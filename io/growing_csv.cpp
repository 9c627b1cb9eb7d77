#include "io/growing_csv.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace sfrdem::io {

void GrowingCsv::open(const std::string& path) {
  table_.write(path);
  file_.close();
  file_.clear();
  file_.open(path, std::ios::app);
  if (!file_) throw std::runtime_error(path + ": cannot be opened to append rows: " + std::strerror(errno));
  path_ = path;
}

void GrowingCsv::add_row(const std::vector<double>& values) {
  table_.add_row(values);
  if (!file_.is_open()) return;
  file_ << CsvTable::row_text(values) << std::flush;
  if (!file_) throw std::runtime_error(path_ + ": cannot append a row: " + std::strerror(errno));
}

}  // namespace sfrdem::io
