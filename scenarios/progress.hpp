#pragma once
// Progress of a long phase, logged every few seconds: percent, simulated tau, particle-steps/s and
// the time still to go.
#include <chrono>
#include <cstdint>
#include <string>

namespace sfrdem::scenarios {

class Progress {
 public:
  Progress(std::string phase, double total_tau, double interval_seconds = 5.0);
  // Called every step or every few steps; logs when the interval has passed.
  void update(double tau_done, std::uint64_t particle_steps);
  void finish(double tau_done, std::uint64_t particle_steps);

 private:
  void log(double tau_done, std::uint64_t particle_steps, bool final);
  std::string phase_;
  double total_tau_;
  double interval_;
  std::chrono::steady_clock::time_point start_, last_;
  std::uint64_t start_particle_steps_ = 0;
  bool started_ = false;
};

}  // namespace sfrdem::scenarios
