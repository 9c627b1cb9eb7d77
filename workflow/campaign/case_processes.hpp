#pragma once
// The cases of a sweep run as `sfrdem run` subprocesses (io/child_process.hpp), each in its own process
// group with its output appended to its log file. Own process groups mean that a Ctrl-C at the
// terminal reaches only the sweep, which forwards it once to every running case (they checkpoint and
// exit 130), instead of each case getting it twice. A case also ends with its sweep: a sweep killed
// outright (SIGKILL) sends its cases SIGTERM through the kernel, so they checkpoint and stop instead
// of running on as orphans, and a sweep started again resumes them.
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace sfrdem::workflow::campaign {

struct EndedCase {
  std::string id;
  int exit_code = -1;  // the exit status, or -1 when a signal killed it
  int signal = 0;      // the signal that killed it
  double seconds = 0.0;
};

class CaseProcesses {
 public:
  CaseProcesses() = default;
  CaseProcesses(const CaseProcesses&) = delete;
  CaseProcesses& operator=(const CaseProcesses&) = delete;
  ~CaseProcesses();  // a sweep that throws must not leave its cases running: they are stopped and waited for

  // Starts `program args...`; throws std::runtime_error when it cannot.
  void start(const std::string& id, const std::string& program, const std::vector<std::string>& args,
             const std::string& log_file);
  std::size_t running() const { return children_.size(); }
  // Waits up to `timeout_seconds` for a case to end.
  std::optional<EndedCase> wait(double timeout_seconds);
  void signal_all(int signal);

 private:
  struct Child {
    std::string id;
    pid_t pid;
    double started;
  };
  std::vector<Child> children_;
};

}  // namespace sfrdem::workflow::campaign
