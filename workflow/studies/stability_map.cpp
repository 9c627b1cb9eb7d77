#include "workflow/studies/stability_map.hpp"

#include "engine/random.hpp"
#include "scenarios/packing/loose_fill.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace sfrdem::workflow {

const char* stability_test_name(StabilityTest test) {
  switch (test) {
    case StabilityTest::collision: return "collision";
    case StabilityTest::packing_at_rest: return "packing_at_rest";
    case StabilityTest::sheared_flow: return "sheared_flow";
  }
  return "?";
}

namespace {

// The project's default coefficients (docs/physics/dem.md §7 D1) for either law, in the engine's normalisation.
SimulationSettings default_settings(ContactLawKind law, Integrator integrator, int threads) {
  SimulationSettings s;
  s.law = law;
  const ContactCoefficients silbert{2e5, 2e5 * 2.0 / 7.0, 50.0, 0.0, 0.5};
  s.pair = law == ContactLawKind::hertz ? hertz_from_silbert(silbert, kPairReferenceHertzRadius) : silbert;
  s.integrator = integrator;
  s.threads = threads;
  s.health.max_overlap_fraction = default_overlap_limit(law);  // as a scene would have it
  return s;
}

ContactCoefficients wall_coefficients(const SimulationSettings& s) {
  const ContactCoefficients silbert{2e5, 2e5 * 2.0 / 7.0, 50.0, 0.0, 0.5};
  return s.law == ContactLawKind::hertz ? hertz_from_silbert(silbert, kWallReferenceHertzRadius) : silbert;
}

double collision_time(const SimulationSettings& s) {
  return collision_scales(s.law, s.pair, 0.5, 0.25, 1.0).collision_time;
}

ParticleState ball(Vec3 x, Vec3 v = Vec3::Zero()) {
  ParticleState p;
  p.x = x;
  p.v = v;
  return p;
}

Wall floor_wall(const SimulationSettings& s) {
  Wall w;
  w.name = "floor";
  w.shape = PlaneWall{};
  w.coefficients = wall_coefficients(s);
  return w;
}

struct Run {
  double energy = NAN;     // the test's energy measure
  double max_overlap = 0.0;
  bool stopped = false;
  std::string diagnosis;
};

// Steps `s` until `t_end`, tracking the largest overlap; a PhysicsFailure is the result, not an error.
template <class After>
void advance(Simulation& s, double t_end, Run& run, After after) {
  try {
    while (s.time() < t_end - 0.5 * s.dt()) {
      s.step();
      run.max_overlap = std::max(run.max_overlap, s.last_health().max_overlap_fraction);
      after();
    }
  } catch (const PhysicsFailure& e) {
    run.stopped = true;
    run.diagnosis = e.what();
  }
}

// Undamped, frictionless head-on collision at 1 d/tau: the energy it ends with.
Run collision(SimulationSettings s, double dt) {
  s.pair.gamma_n = 0.0;
  s.pair.mu = 0.0;
  s.gravity = Vec3::Zero();
  s.dt = dt;
  Simulation sim(s);
  sim.particles().add(ball(Vec3(-0.52, 0, 0), Vec3(0.5, 0, 0)));
  sim.particles().add(ball(Vec3(0.52, 0, 0), Vec3(-0.5, 0, 0)));
  sim.initialise();
  const double e0 = sim.kinetic_energy();
  Run run;
  advance(sim, 0.2, run, [] {});
  if (!run.stopped) run.energy = std::fabs(sim.kinetic_energy() / e0 - 1.0);
  return run;
}

// A small column settled on a floor (periodic sideways), made once per law at a fine step with a
// drag and then restored for every step size.
std::string settled_column(const SimulationSettings& base) {
  SimulationSettings s = base;
  s.dt = 0.02 * collision_time(base);
  Simulation sim(s);
  scenarios::LooseFillSettings fill;
  fill.region.x_hi = fill.region.y_hi = 4.2;
  fill.region.periodic_y = true;
  fill.count = 96;
  fill.seed = 4;
  for (ParticleState p : scenarios::loose_fill(fill)) {
    p.x.x() = std::fmod(p.x.x() + 4.2, 4.2);  // x is periodic too: the fill's x margin is not needed
    sim.particles().add(p);
  }
  sim.boundaries().set_periodic_box(Vec3::Zero(), Vec3(4.2, 4.2, 50.0), {true, true, false});
  sim.add_wall(floor_wall(s));
  sim.initialise();
  // Fall, then settle under a gentle drag until at rest (KE/N ~ 1e-12 m g d). A strong drag would
  // hold the loose column in a slow, overdamped creep instead.
  sim.run(static_cast<std::uint64_t>(4.0 / s.dt));
  sim.set_viscous_damping(0.5);
  sim.run(static_cast<std::uint64_t>(20.0 / s.dt));
  sim.set_viscous_damping(0.0);
  std::ostringstream state;
  sim.save_state(state);
  return state.str();
}

// The settled column run for 1 tau at `dt`: the kinetic energy per particle it ends with, in m g d.
Run packing_at_rest(const SimulationSettings& base, const std::string& state, double dt) {
  Simulation sim(base);
  sim.boundaries().set_periodic_box(Vec3::Zero(), Vec3(4.2, 4.2, 50.0), {true, true, false});
  sim.add_wall(floor_wall(base));
  std::istringstream in(state);
  sim.load_state(in);
  sim.set_dt(dt);
  Run run;
  advance(sim, sim.time() + 1.0, run, [] {});
  if (!run.stopped) run.energy = sim.kinetic_energy() / static_cast<double>(sim.particles().size());
  return run;
}

// Flow down a rough incline (gravity tilted by 26 degrees, a frozen bumpy base, periodic sideways):
// the kinetic energy per particle averaged over its second half tau.
Run sheared_flow(SimulationSettings s, double dt) {
  s.dt = dt;
  s.gravity = Vec3(std::sin(26.0 * M_PI / 180.0), 0.0, -std::cos(26.0 * M_PI / 180.0));
  Simulation sim(s);
  Random random(8);
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i) {
      auto p = ball(Vec3(0.5 + 1.0 * i, 0.5 + 1.0 * j, 0.5 + random.uniform(-0.2, 0.2)));
      p.group = Group::frozen;
      sim.particles().add(p);
    }
  // Five mobile layers of 5 x 5 at a spacing of 1.2 d, jittered by less than the gap.
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 5; ++i)
        sim.particles().add(ball(Vec3(0.6 + 1.2 * i + random.uniform(-0.05, 0.05), 0.6 + 1.2 * j + random.uniform(-0.05, 0.05),
                                      1.9 + 1.1 * k)));
  sim.boundaries().set_periodic_box(Vec3::Zero(), Vec3(6.0, 6.0, 50.0), {true, true, false});
  sim.initialise();
  Run run;
  double sum = 0.0;
  int samples = 0;
  advance(sim, 1.0, run, [&] {
    if (sim.time() > 0.5) {
      sum += sim.last_health().kinetic_energy;
      ++samples;
    }
  });
  if (!run.stopped && samples) run.energy = sum / samples / 125.0;
  return run;
}

}  // namespace

std::vector<StabilityPoint> stability_map(const StabilitySettings& settings) {
  std::vector<StabilityPoint> points;
  for (const auto law : {ContactLawKind::hooke, ContactLawKind::hertz})
    for (const auto integrator : {Integrator::velocity_verlet, Integrator::symplectic_euler}) {
      const SimulationSettings base = default_settings(law, integrator, settings.threads);
      const double tc = collision_time(base);
      const std::string column = settled_column(base);
      // The finest step is the reference of the packing and flow energies and of the overlaps.
      std::map<StabilityTest, Run> reference;
      for (const double fraction : settings.dt_over_tc) {
        const double dt = fraction * tc;
        for (const auto test : {StabilityTest::collision, StabilityTest::packing_at_rest, StabilityTest::sheared_flow}) {
          const Run run = test == StabilityTest::collision         ? collision(base, dt)
                          : test == StabilityTest::packing_at_rest ? packing_at_rest(base, column, dt)
                                                                   : sheared_flow(base, dt);
          if (!reference.count(test)) reference[test] = run;
          const Run& ref = reference[test];
          StabilityPoint p{integrator, law, test, fraction, run.energy, run.max_overlap, run.stopped, run.diagnosis};
          if (test == StabilityTest::sheared_flow && !run.stopped) p.energy_error = std::fabs(run.energy / ref.energy - 1.0);
          // Unphysical without a stop: a collision that gains or loses half its energy, a packing at
          // rest that starts to move (KE/N above 1e-4 m g d, from about 1e-12 at rest).
          if (!run.stopped && test == StabilityTest::collision && !(p.energy_error < 0.5)) p.failed = true;
          if (!run.stopped && test == StabilityTest::packing_at_rest && !(run.energy < 1e-4)) p.failed = true;
          points.push_back(p);
        }
      }
    }
  return points;
}

nlohmann::json dt_rule_from_map(const std::vector<StabilityPoint>& points) {
  nlohmann::json rule = nlohmann::json::array();
  for (const auto law : {ContactLawKind::hooke, ContactLawKind::hertz})
    for (const auto integrator : {Integrator::velocity_verlet, Integrator::symplectic_euler}) {
      std::map<StabilityTest, double> overlap_ref, energy_ref;
      double safe = 0.0, failure = INFINITY;
      std::map<double, bool> accurate;
      for (const auto& p : points) {
        if (p.law != law || p.integrator != integrator) continue;
        if (!overlap_ref.count(p.test)) overlap_ref[p.test] = p.max_overlap, energy_ref[p.test] = p.energy_error;
        if (p.failed) failure = std::min(failure, p.dt_over_tc);
        // At rest: no more trembling than the finest step leaves (Hertz without tangential damping never
        // quite stops, docs/physics/dem.md D2), and none at all to speak of (1e-8 m g d).
        const bool energy_ok = p.test == StabilityTest::packing_at_rest
                                   ? p.energy_error <= std::max(1e-8, 2.0 * energy_ref[p.test])
                                   : p.energy_error < 0.01;
        const bool overlap_ok = std::fabs(p.max_overlap / overlap_ref[p.test] - 1.0) < 0.1;
        if (!accurate.count(p.dt_over_tc)) accurate[p.dt_over_tc] = true;
        accurate[p.dt_over_tc] = accurate[p.dt_over_tc] && !p.failed && energy_ok && overlap_ok;
      }
      for (const auto& [fraction, ok] : accurate) {
        if (!ok) break;
        safe = fraction;
      }
      rule.push_back({{"law", law_name(law)},
                      {"integrator", integrator_name(integrator)},
                      {"accurate_up_to_dt_over_tc", safe},
                      {"fails_from_dt_over_tc", std::isfinite(failure) ? nlohmann::json(failure) : nlohmann::json()}});
    }
  return rule;
}

}  // namespace sfrdem::workflow
