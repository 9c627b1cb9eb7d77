#include "engine/time_step_rule.hpp"

#include <sstream>

namespace sfrdem {

TimeStepAssessment assess_time_step(const TimeStepContext& c) {
  const double fraction = c.dt / c.pair.collision_time;
  std::ostringstream s;
  s.precision(3);
  s << describe_time_step(c) << ": dt = " << fraction << " t_c";
  if (fraction > kUnstableStepFraction) {
    s << ", beyond the failure line of the stability map (" << kUnstableStepFraction
      << " t_c); use dt <= " << kAccurateStepFraction * c.pair.collision_time << " tau";
    return {TimeStepVerdict::unstable, fraction, s.str()};
  }
  if (fraction > kAccurateStepFraction) {
    s << ", outside the accurate range (dt <= " << kAccurateStepFraction << " t_c = "
      << kAccurateStepFraction * c.pair.collision_time << " tau)";
    return {TimeStepVerdict::inaccurate, fraction, s.str()};
  }
  return {TimeStepVerdict::safe, fraction, s.str()};
}

}  // namespace sfrdem
