#pragma once
// The time-step rule read off the stability map (`sfrdem study stability`, docs/speed-accuracy.md):
// with either integrator and either law, every test stays accurate (energies within 1 %, overlaps
// within 10 %) up to dt = 0.1 t_c and fails from dt = 0.45 t_c, t_c being the duration of a pair
// collision at 1 d/tau. Scenes warn above the first line and refuse to start above 0.4 t_c.
#include "engine/health_check.hpp"

#include <string>

namespace sfrdem {

inline constexpr double kAccurateStepFraction = 0.1;   // dt / t_c
inline constexpr double kUnstableStepFraction = 0.4;   // dt / t_c, just below the first failure (0.45)

enum class TimeStepVerdict { safe, inaccurate, unstable };

struct TimeStepAssessment {
  TimeStepVerdict verdict;
  double dt_over_tc;
  std::string message;
};

TimeStepAssessment assess_time_step(const TimeStepContext& context);

}  // namespace sfrdem
