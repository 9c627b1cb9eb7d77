#include "scenarios/run/interrupt.hpp"

#include <atomic>
#include <csignal>

namespace sfrdem::scenarios {

namespace {
volatile std::sig_atomic_t flag = 0;
extern "C" void on_signal(int) { flag = 1; }
}  // namespace

InterruptGuard::InterruptGuard() {
  flag = 0;  // a new run starts without a pending stop
  previous_int_ = std::signal(SIGINT, on_signal);
  previous_term_ = std::signal(SIGTERM, on_signal);
}

InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, previous_int_);
  std::signal(SIGTERM, previous_term_);
}

bool InterruptGuard::requested() { return flag != 0; }
void InterruptGuard::request() { flag = 1; }
void InterruptGuard::clear() { flag = 0; }

}  // namespace sfrdem::scenarios
