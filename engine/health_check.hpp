#pragma once
// A cheap check after every step: non-finite values, the largest overlap against a law-aware
// threshold, speeds no packing can reach, and kinetic energy that runs away while nothing drives it.
// A failing run stops with PhysicsFailure, whose message says where and how, and compares dt with
// the collision time and the critical step of the law in use (docs/physics/dem.md §2.7, §3).
#include "engine/contact_law.hpp"
#include "engine/vec3.hpp"

#include <cstdint>
#include <deque>
#include <functional>
#include <stdexcept>
#include <string>

namespace sfrdem {

struct HealthLimits {
  double max_overlap_fraction = 0.1;  // largest overlap / smaller diameter
  double max_speed = 100.0;           // d/tau; a free fall from 5000 d stays below it
  double ke_growth_factor = 10.0;     // kinetic energy may not grow by more than this ...
  int ke_window_steps = 1000;         // ... within this many steps ...
  double ke_floor_per_particle = 0.5; // ... once above this many m d^2/tau^2 per particle
};

// Default overlap limit by law: Hertz pour impacts legitimately reach 0.06-0.075 d (docs/physics/dem.md §3).
double default_overlap_limit(ContactLawKind kind);

class PhysicsFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What one step measured, reduced over blocks.
struct StepHealth {
  double max_overlap_fraction = 0.0;
  std::uint64_t overlap_id_i = 0, overlap_id_j = 0;  // ids; j = 0 with a wall name for walls
  std::string overlap_wall;
  Vec3 overlap_position = Vec3::Zero();
  double max_speed_squared = 0.0;
  std::uint64_t fastest_id = 0;  // looked up only when the speed is above the monitor's limit
  bool non_finite = false;
  std::uint64_t non_finite_id = 0;
  Vec3 non_finite_position = Vec3::Zero();
  double kinetic_energy = 0.0;
};

// The numbers a diagnosis compares dt with.
struct TimeStepContext {
  double dt;
  ContactLawKind law;
  CollisionScales pair;  // at the reference impact speed
  double reference_speed;
};

class HealthMonitor {
 public:
  explicit HealthMonitor(HealthLimits limits = {}) : limits_(limits) {}
  const HealthLimits& limits() const { return limits_; }
  // Throws PhysicsFailure on the first violated limit. The time-step context is asked for only then.
  void check(const StepHealth& h, std::uint64_t step, double time, std::size_t particles,
             const std::function<TimeStepContext()>& context);
  void reset() {
    window_.clear();
    steps_seen_ = 0;
  }
  // The recent kinetic energies are state: a resumed run must judge runaway exactly as before.
  struct Sample {
    std::uint64_t step;
    double kinetic_energy;
  };
  const std::deque<Sample>& window() const { return window_; }
  std::uint64_t steps_seen() const { return steps_seen_; }
  void restore(std::deque<Sample> window, std::uint64_t steps_seen) {
    window_ = std::move(window);
    steps_seen_ = steps_seen;
  }

 private:
  HealthLimits limits_;
  // Candidates for the largest kinetic energy of the last ke_window_steps steps, decreasing from the
  // front (a sliding-window maximum): a bounce, whose energy dips to zero at full compression, is
  // judged against the energy before impact, not against the dip.
  std::deque<Sample> window_;
  std::uint64_t steps_seen_ = 0;
};

std::string describe_time_step(const TimeStepContext& context);

}  // namespace sfrdem
