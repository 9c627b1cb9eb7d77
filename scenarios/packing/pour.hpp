#pragma once
// The thesis's pour (docs/physics/dem.md §4.2, §5.1): particles enter at rest at random non-overlapping positions
// in a thin region near the top, at a steady rate, until all are in. Insertions happen at events
// every `interval`; the cumulative number due at event k is rate * (k + 1) * interval.
#include "engine/random.hpp"
#include "engine/simulation.hpp"
#include "scenarios/packing/region.hpp"

#include <cstdint>
#include <iosfwd>

namespace sfrdem::scenarios {

struct PourSettings {
  FillRegion region;       // where particles appear
  double rate = 378.0;     // particles per tau
  std::uint64_t count = 0; // particles to pour
  double interval = 0.02;  // tau between insertion events
  double diameter = 1.0;
  double density = 6.0 / M_PI;
  std::uint64_t seed = 1;
  int attempts = 50;       // random positions tried per particle before it waits for the next event
};

class Pourer {
 public:
  Pourer(PourSettings settings, double t_start);
  // Inserts what is due by the simulation's clock; cheap when nothing is. Call after every step.
  void insert_due(Simulation& simulation);
  bool done() const { return inserted_ >= settings_.count; }
  std::uint64_t inserted() const { return inserted_; }
  std::uint64_t deferred() const { return deferred_; }  // placements that had to wait for a later event
  // When the last particle is expected in (the thesis's 238 tau for 90,000 at 378/tau).
  double scheduled_end() const;
  void save(std::ostream& out) const;
  void load(std::istream& in);

 private:
  PourSettings settings_;
  double t_start_;
  std::uint64_t event_ = 0;
  std::uint64_t inserted_ = 0;
  std::uint64_t deferred_ = 0;
  Random random_;
};

}  // namespace sfrdem::scenarios
