#include "scenarios/progress.hpp"

#include <spdlog/spdlog.h>

#include <cmath>

namespace sfrdem::scenarios {

Progress::Progress(std::string phase, double total_tau, double interval_seconds)
    : phase_(std::move(phase)), total_tau_(total_tau), interval_(interval_seconds) {
  start_ = last_ = std::chrono::steady_clock::now();
}

namespace {
std::string duration_text(double seconds) {
  if (!std::isfinite(seconds)) return "?";
  const long s = static_cast<long>(seconds + 0.5);
  char buffer[32];
  if (s >= 3600) std::snprintf(buffer, sizeof buffer, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  else if (s >= 60) std::snprintf(buffer, sizeof buffer, "%ldm%02lds", s / 60, s % 60);
  else std::snprintf(buffer, sizeof buffer, "%lds", s);
  return buffer;
}
}  // namespace

void Progress::update(double tau_done, std::uint64_t particle_steps) {
  if (!started_) {
    started_ = true;
    start_particle_steps_ = particle_steps;
  }
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_) return;
  last_ = now;
  log(tau_done, particle_steps, false);
}

void Progress::finish(double tau_done, std::uint64_t particle_steps) {
  if (!started_) start_particle_steps_ = particle_steps;
  log(tau_done, particle_steps, true);
}

void Progress::log(double tau_done, std::uint64_t particle_steps, bool final) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? (particle_steps - start_particle_steps_) / elapsed : 0.0;
  const double fraction = total_tau_ > 0 ? std::min(tau_done / total_tau_, 1.0) : 1.0;
  const double to_go = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : NAN;
  if (final)
    spdlog::info("{}: done, {:.2f} tau in {}, {:.2f} M particle-steps/s", phase_, tau_done, duration_text(elapsed),
                 rate / 1e6);
  else
    spdlog::info("{}: {:5.1f}%  t = {:.2f} of {:.2f} tau  {:.2f} M particle-steps/s  {} to go", phase_,
                 100.0 * fraction, tau_done, total_tau_, rate / 1e6, duration_text(to_go));
}

}  // namespace sfrdem::scenarios
