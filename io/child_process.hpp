#pragma once
// Starting other programs: a sweep's cases (`sfrdem run`), a report's plot scripts (python3) and, in
// the tests, sfrdem itself. One way for all of them: fork and exec, never a shell (so no quoting); the
// child's output and errors together in a log file; the child in a process group of its own, so that
// a Ctrl-C at the terminal reaches only its parent, which decides what to forward; and the child sent
// SIGTERM when its parent dies, even by SIGKILL (PR_SET_PDEATHSIG), so that no orphan runs on.
#include <string>
#include <sys/types.h>
#include <vector>

namespace sfrdem::io {

struct ChildProgram {
  std::string program;  // a path; a name without a slash is looked up in PATH
  std::vector<std::string> args;
  std::string log_file;    // stdout and stderr
  bool append_log = true;  // false: the log starts empty
  std::vector<std::string> environment;  // "NAME=value", each replacing what the child would inherit
};

// Starts the child and returns its pid; throws std::runtime_error when no process can be made. A child
// that cannot open its log exits 126, one whose program cannot be executed 127.
//
// A campaign runs for hours, and its user may rebuild sfrdem meanwhile: when `program` is this very
// executable the child execs /proc/self/exe, which names the running file itself even when it has
// been deleted or replaced since (argv[0] keeps the path), so the cases still to start run the code
// the campaign started with.
pid_t start_child(const ChildProgram& child);

// Waits for the child to end: its exit status, or 128 + the signal that ended it (-1 when `pid` is
// no child of this process).
int wait_for_child(pid_t pid);

}  // namespace sfrdem::io
