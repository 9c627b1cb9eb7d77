#include "engine/health_check.hpp"

#include <cmath>
#include <sstream>

namespace sfrdem {

double default_overlap_limit(ContactLawKind kind) { return kind == ContactLawKind::hooke ? 0.05 : 0.1; }

std::string describe_time_step(const TimeStepContext& c) {
  std::ostringstream s;
  s.precision(4);
  s << "dt = " << c.dt << " tau; " << law_name(c.law) << " pair contact at v = " << c.reference_speed
    << " d/tau: collision time t_c = " << c.pair.collision_time << " tau (t_c/dt = "
    << c.pair.collision_time / c.dt << "), critical step 2/omega_0 = " << c.pair.critical_step
    << " tau (dt is " << c.dt / c.pair.critical_step << " of it)";
  return s.str();
}

void HealthMonitor::check(const StepHealth& h, std::uint64_t step, double time, std::size_t particles,
                          const std::function<TimeStepContext()>& context_of) {
  auto fail = [&](const std::string& what) {
    const TimeStepContext context = context_of();
    std::ostringstream s;
    s.precision(6);
    s << "physics failure at step " << step << " (t = " << time << " tau): " << what
      << "; largest overlap " << h.max_overlap_fraction << " of a diameter";
    if (h.max_overlap_fraction > 0.0) {
      s << " (particle " << h.overlap_id_i;
      if (!h.overlap_wall.empty()) s << " against wall '" << h.overlap_wall << "'";
      else s << " against particle " << h.overlap_id_j;
      s << " at (" << h.overlap_position.x() << ", " << h.overlap_position.y() << ", " << h.overlap_position.z()
        << "))";
    }
    s << "; " << describe_time_step(context);
    if (context.dt > 0.5 * context.pair.critical_step || context.pair.collision_time / context.dt < 20.0)
      s << ". The time step is too large for this contact law: reduce dt";
    throw PhysicsFailure(s.str());
  };
  if (h.non_finite) {
    std::ostringstream s;
    s << "non-finite position or velocity of particle " << h.non_finite_id;
    fail(s.str());
  }
  if (h.max_overlap_fraction > limits_.max_overlap_fraction) {
    std::ostringstream s;
    s << "overlap above the limit " << limits_.max_overlap_fraction;
    fail(s.str());
  }
  if (h.max_speed_squared > limits_.max_speed * limits_.max_speed) {
    std::ostringstream s;
    s << "particle " << h.fastest_id << " moves at " << std::sqrt(h.max_speed_squared) << " d/tau, above the limit "
      << limits_.max_speed;
    fail(s.str());
  }
  if (limits_.ke_window_steps > 0) {
    const auto window = static_cast<std::uint64_t>(limits_.ke_window_steps);
    while (!window_.empty() && window_.front().step + window < step) window_.pop_front();
    const double floor = limits_.ke_floor_per_particle * static_cast<double>(particles);
    if (steps_seen_ >= window && !window_.empty() && h.kinetic_energy > floor &&
        h.kinetic_energy > limits_.ke_growth_factor * window_.front().kinetic_energy) {
      std::ostringstream s;
      s << "kinetic energy ran away: " << h.kinetic_energy << " now, at most " << window_.front().kinetic_energy
        << " in the previous " << limits_.ke_window_steps << " steps";
      fail(s.str());
    }
    while (!window_.empty() && window_.back().kinetic_energy <= h.kinetic_energy) window_.pop_back();
    window_.push_back({step, h.kinetic_energy});
    ++steps_seen_;
  }
}

}  // namespace sfrdem
