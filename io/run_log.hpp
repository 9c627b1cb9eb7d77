#pragma once
// run.log: what a command that writes a results folder says (its start, progress, warnings and how
// it ended), kept in that folder with the date, and appended to by every resumption, so that a long
// run's story outlives the terminal it was started from. While a RunLog lives, every line of the
// program's log also goes to the file, flushed as it is written. It adds and removes a sink of the
// default logger, so it is made and destroyed while no other thread logs, and never nested.
#include <spdlog/common.h>

#include <memory>
#include <string>

namespace spdlog::sinks {
class sink;
}

namespace sfrdem::io {

class RunLog {
 public:
  // Throws std::runtime_error naming the file when it cannot be opened.
  explicit RunLog(const std::string& dir);
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;
  // A line for run.log alone (the terminal hears of it otherwise, as an error on stderr).
  void note(spdlog::level::level_enum level, const std::string& text);

 private:
  std::shared_ptr<spdlog::sinks::sink> sink_;
  spdlog::level::level_enum previous_flush_level_;
};

}  // namespace sfrdem::io
