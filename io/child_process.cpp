#include "io/child_process.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <stdexcept>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace sfrdem::io {

namespace {

std::string executable_to_run(const std::string& program) {
  std::error_code error;
  const std::string self = std::filesystem::read_symlink("/proc/self/exe", error).string();
  if (!error && (self == program || self == program + " (deleted)")) return "/proc/self/exe";
  return program;
}

// The parent's environment with `replacements` ("NAME=value") in place of the same names.
std::vector<std::string> environment_with(const std::vector<std::string>& replacements) {
  std::vector<std::string> out = replacements;
  for (char** e = environ; *e; ++e) {
    const std::string entry(*e);
    bool replaced = false;
    for (const std::string& r : replacements) {
      const std::size_t name_end = r.find('=');
      if (name_end != std::string::npos && entry.compare(0, name_end + 1, r, 0, name_end + 1) == 0) replaced = true;
    }
    if (!replaced) out.push_back(entry);
  }
  return out;
}

std::vector<char*> pointers(std::vector<std::string>& words) {
  std::vector<char*> out;
  for (auto& w : words) out.push_back(w.data());
  out.push_back(nullptr);
  return out;
}

}  // namespace

pid_t start_child(const ChildProgram& child) {
  // Everything the child needs is made before the fork: after it, only async-signal-safe calls.
  std::vector<std::string> words{child.program};
  words.insert(words.end(), child.args.begin(), child.args.end());
  std::vector<std::string> environment = environment_with(child.environment);
  const std::vector<char*> argv = pointers(words);
  const std::vector<char*> envp = pointers(environment);
  const std::string executable = executable_to_run(child.program);
  const bool search_path = executable.find('/') == std::string::npos;
  const int log_flags = O_WRONLY | O_CREAT | (child.append_log ? O_APPEND : O_TRUNC);

  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("cannot start " + child.program + ": " + std::strerror(errno));
  if (pid > 0) {
    ::setpgid(pid, pid);  // as the child does: whichever runs first, the group exists on return
    return pid;
  }
  // The child: its own process group; SIGINT and SIGTERM at their defaults and unblocked, even if the
  // parent was started with them ignored (a background job), so that the program's own handlers take
  // them.
  ::setpgid(0, 0);
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) ::_exit(127);  // the parent died before prctl took effect
  ::signal(SIGINT, SIG_DFL);
  ::signal(SIGTERM, SIG_DFL);
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  const int log = ::open(child.log_file.c_str(), log_flags, 0644);
  if (log < 0) ::_exit(126);
  ::dup2(log, STDOUT_FILENO);
  ::dup2(log, STDERR_FILENO);
  if (log > STDERR_FILENO) ::close(log);
  if (search_path) ::execvpe(executable.c_str(), argv.data(), envp.data());
  else ::execve(executable.c_str(), argv.data(), envp.data());
  ::_exit(127);
}

int wait_for_child(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace sfrdem::io
