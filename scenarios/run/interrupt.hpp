#pragma once
// SIGINT and SIGTERM stop a run cleanly: the handlers only raise a flag, and the run checks it
// between steps, writes a checkpoint and throws Interrupted.
#include <stdexcept>

namespace sfrdem::scenarios {

class InterruptGuard {
 public:
  InterruptGuard();   // installs the handlers (nesting is allowed)
  ~InterruptGuard();  // restores the previous ones
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  static bool requested();
  static void request();  // as if a signal had arrived (tests)
  static void clear();

 private:
  void (*previous_int_)(int);
  void (*previous_term_)(int);
};

class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sfrdem::scenarios
