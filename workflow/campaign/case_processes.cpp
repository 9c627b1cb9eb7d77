#include "workflow/campaign/case_processes.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/prctl.h>
#include <stdexcept>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace sfrdem::workflow::campaign {

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A campaign runs for hours, and its user may rebuild sfrdem meanwhile: the cases still to start must
// run the code the campaign started with, not turn into exit-127 failures (the file gone) or runs of
// other code (the file replaced). When `program` is this very executable, the child therefore execs
// /proc/self/exe, which names the running file itself, even deleted; argv[0] keeps the path.
std::string executable_to_run(const std::string& program) {
  std::error_code error;
  const std::string self = std::filesystem::read_symlink("/proc/self/exe", error).string();
  if (!error && (self == program || self == program + " (deleted)")) return "/proc/self/exe";
  return program;
}

}  // namespace

void CaseProcesses::start(const std::string& id, const std::string& program, const std::vector<std::string>& args,
                          const std::string& log_file) {
  std::vector<std::string> words{program};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);

  const std::string executable = executable_to_run(program);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("cannot start " + program + " for case " + id + ": " + std::strerror(errno));
  if (pid == 0) {
    // The child: only async-signal-safe calls until exec. Its own process group; SIGINT and SIGTERM at
    // their defaults and unblocked, even if the sweep was started with them ignored (a background
    // job), so that the case's own handlers take them.
    ::setpgid(0, 0);
    // A case ends with its sweep: when the sweep dies, even by SIGKILL, the case gets SIGTERM,
    // checkpoints and stops, so a sweep started again resumes it and no orphan runs beside it.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);  // the sweep died before prctl took effect
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    const int log = ::open(log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (log < 0) ::_exit(126);
    ::dup2(log, STDOUT_FILENO);
    ::dup2(log, STDERR_FILENO);
    if (log > STDERR_FILENO) ::close(log);
    ::execve(executable.c_str(), argv.data(), environ);
    ::_exit(127);  // exec failed: the case fails with exit 127
  }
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

}  // namespace sfrdem::workflow::campaign
