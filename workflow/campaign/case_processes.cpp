#include "workflow/campaign/case_processes.hpp"

#include "io/child_process.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <stdexcept>
#include <sys/wait.h>
#include <thread>

namespace sfrdem::workflow::campaign {

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

void CaseProcesses::start(const std::string& id, const std::string& program, const std::vector<std::string>& args,
                          const std::string& log_file) {
  try {
    children_.push_back({id, io::start_child({program, args, log_file, /*append_log=*/true, {}}), now()});
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + " for case " + id);
  }
}

std::optional<EndedCase> CaseProcesses::wait(double timeout_seconds) {
  const double until = now() + timeout_seconds;
  while (!children_.empty()) {
    for (std::size_t k = 0; k < children_.size(); ++k) {
      int status = 0;
      const pid_t r = ::waitpid(children_[k].pid, &status, WNOHANG);
      if (r == 0 || (r < 0 && errno == EINTR)) continue;
      EndedCase ended;
      ended.id = children_[k].id;
      ended.seconds = now() - children_[k].started;
      if (r > 0 && WIFEXITED(status)) {
        ended.exit_code = WEXITSTATUS(status);
      } else if (r > 0 && WIFSIGNALED(status)) {
        ended.signal = WTERMSIG(status);
      }
      children_.erase(children_.begin() + static_cast<std::ptrdiff_t>(k));
      return ended;
    }
    if (now() >= until) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return std::nullopt;
}

void CaseProcesses::signal_all(int signal) {
  for (const auto& c : children_) ::kill(c.pid, signal);
}

CaseProcesses::~CaseProcesses() {
  signal_all(SIGTERM);
  for (const auto& c : children_) {
    int status = 0;
    while (::waitpid(c.pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
}

}  // namespace sfrdem::workflow::campaign
