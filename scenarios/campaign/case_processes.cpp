#include "scenarios/campaign/case_processes.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>
#include <thread>

extern char** environ;

namespace sfrdem::scenarios::campaign {

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

void CaseProcesses::start(const std::string& id, const std::string& program, const std::vector<std::string>& args,
                          const std::string& log_file) {
  std::vector<std::string> words{program};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  // Own process group; SIGINT and SIGTERM at their defaults and unblocked, even if the sweep was
  // started with them ignored (a background job), so that the case's own handlers take them.
  sigset_t defaults, none;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  sigemptyset(&none);
  posix_spawnattr_setpgroup(&attributes, 0);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, program.c_str(), &files, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attributes);
  if (error != 0) throw std::runtime_error("cannot start " + program + " for case " + id + ": " + std::strerror(error));
  children_.push_back({id, pid, now()});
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

}  // namespace sfrdem::scenarios::campaign
