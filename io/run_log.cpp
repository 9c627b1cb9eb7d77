#include "io/run_log.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace sfrdem::io {

RunLog::RunLog(const std::string& dir) {
  const std::string path = (std::filesystem::path(dir) / "run.log").string();
  try {
    sink_ = std::make_shared<spdlog::sinks::basic_file_sink_mt>(path, /*truncate=*/false);
  } catch (const spdlog::spdlog_ex& e) {
    throw std::runtime_error(path + ": cannot be opened: " + e.what());
  }
  sink_->set_pattern("[%Y-%m-%d %H:%M:%S] %l: %v");
  auto logger = spdlog::default_logger();
  logger->sinks().push_back(sink_);
  previous_flush_level_ = logger->flush_level();
  logger->flush_on(spdlog::level::trace);
}

RunLog::~RunLog() {
  auto logger = spdlog::default_logger();
  auto& sinks = logger->sinks();
  sinks.erase(std::remove(sinks.begin(), sinks.end(), sink_), sinks.end());
  logger->flush_on(previous_flush_level_);
}

void RunLog::note(spdlog::level::level_enum level, const std::string& text) {
  // A log that cannot be written (a full disk) must not replace the error being reported.
  try {
    sink_->log(spdlog::details::log_msg(spdlog::default_logger()->name(), level, text));
    sink_->flush();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sfrdem: run.log: %s\n", e.what());
  }
}

}  // namespace sfrdem::io
