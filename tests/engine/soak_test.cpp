// Soak tests: long runs whose books must balance. They take minutes, so they run only when asked:
//     SFRDEM_SOAK=1 build/tests/sfrdem_engine_tests --gtest_filter='Soak.*'
// (docs/reliability.md). Elsewhere they are skipped.
//
// A bed that never settles: frictionless, undamped Hertz spheres (no dissipation at all) dropped on a
// floor in a periodic box under gravity, bouncing for 300 tau. Velocity Verlet is of second order, so
// halving the step must shrink the band the total energy (kinetic, gravitational, elastic) wanders in
// by at least the second order's factor of four. It is symplectic only where the force is smooth: each
// contact switches on between two steps, and at the fast preset's 0.05 t_c that leaves a small
// secular gain (measured 0.5 % of the kinetic energy over 300 tau; it falls about as dt^4.7, 26 times
// for a halved step). At 0.025 t_c no drift may exceed the band.
// A dense sheared gas with friction and damping keeps its total momentum to round-off for 2e5 steps.
#include "test_support.hpp"

#include "engine/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numeric>
#include <vector>

namespace sfrdem::testing {
namespace {

bool soak_asked() {
  const char* v = std::getenv("SFRDEM_SOAK");
  return v && std::string(v) == "1";
}

// A loose lattice of n x n x layers spheres above a floor, periodic in x and y.
Simulation bouncing_bed(SimulationSettings settings, int n, int layers, std::uint64_t seed) {
  settings.gravity = Vec3(0, 0, -1);
  Simulation s(std::move(settings));
  Random random(seed);
  const double a = 1.25;
  std::uint64_t id = 1;
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec3 x(a * (i + 0.5), a * (j + 0.5), 0.6 + a * k);
        s.particles().add(sphere(id++, x, Vec3(random.uniform(-0.5, 0.5), random.uniform(-0.5, 0.5), random.uniform(-0.5, 0.5))));
      }
  ContactCoefficients floor = s.settings().pair;
  s.add_wall(plane_wall(Vec3::Zero(), Vec3(0, 0, 1), floor, "floor"));
  s.boundaries().set_periodic_box(Vec3::Zero(), Vec3(a * n, a * n, a * layers + 50.0), {true, true, false});
  s.initialise();
  return s;
}

double gravitational_energy(const Simulation& s) {
  double e = 0.0;
  for (std::size_t i = 0; i < s.particles().size(); ++i) e += s.particles().mass[i] * s.particles().x[i].z();
  return e;
}

struct EnergyBand {
  double width;        // largest |E - E0|, relative to the mean kinetic energy
  double drift;        // least-squares slope of E over the run times its length, same units
  double kinetic;      // mean kinetic energy
};

EnergyBand energy_band(double dt, double duration) {
  auto settings = hertz_settings();
  settings.pair.gamma_n = 0.0;
  settings.pair.gamma_t = 0.0;
  settings.pair.mu = 0.0;
  settings.dt = dt;
  Simulation s = bouncing_bed(settings, 10, 12, 5);
  auto total = [&] { return s.kinetic_energy() + s.elastic_energy() + gravitational_energy(s); };
  const double e0 = total();
  const auto samples = static_cast<int>(std::lround(duration / 0.5));
  const auto steps = static_cast<std::uint64_t>(std::llround(0.5 / dt));
  std::vector<double> t, e;
  double kinetic = 0.0;
  for (int k = 1; k <= samples; ++k) {
    s.run(steps);
    t.push_back(s.time());
    e.push_back(total() - e0);
    kinetic += s.kinetic_energy() / samples;
  }
  const double tm = std::accumulate(t.begin(), t.end(), 0.0) / t.size();
  const double em = std::accumulate(e.begin(), e.end(), 0.0) / e.size();
  double sxy = 0, sxx = 0, width = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    sxy += (t[k] - tm) * (e[k] - em);
    sxx += (t[k] - tm) * (t[k] - tm);
    width = std::max(width, std::fabs(e[k]));
  }
  return {width / kinetic, sxy / sxx * duration / kinetic, kinetic};
}

TEST(Soak, AnUndampedBouncingBedKeepsItsEnergyToSecondOrder) {
  if (!soak_asked()) GTEST_SKIP() << "a soak test: set SFRDEM_SOAK=1 to run it";
  const double tc = collision_scales(ContactLawKind::hertz, hertz_settings().pair, 0.5, 0.25, 1.0).collision_time;
  const double duration = 300.0;
  const EnergyBand coarse = energy_band(0.05 * tc, duration), fine = energy_band(0.025 * tc, duration);
  std::cout << "energy band over " << duration << " tau (relative to the mean KE " << coarse.kinetic
            << "): dt = 0.05 t_c " << coarse.width << " (drift " << coarse.drift << "), dt = 0.025 t_c "
            << fine.width << " (drift " << fine.drift << "); ratio " << coarse.width / fine.width << "\n";
  EXPECT_GT(coarse.kinetic, 1.0);  // the bed is still bouncing: the books have something to keep
  EXPECT_LT(coarse.width, 0.01);
  EXPECT_GT(coarse.width / fine.width, 4.0);
  // At the finer step no drift beyond the band: a secular error would grow over the run and dominate it.
  EXPECT_LT(std::fabs(fine.drift), fine.width);
}

TEST(Soak, ADampedFrictionalGasKeepsItsMomentumToRoundOff) {
  if (!soak_asked()) GTEST_SKIP() << "a soak test: set SFRDEM_SOAK=1 to run it";
  auto settings = hooke_settings();
  settings.pair.gamma_t = 25.0;
  Simulation s(settings);
  Random random(3);
  std::uint64_t id = 1;
  const int n = 14;
  const double a = 1.08;  // dense: about 0.41 solid fraction
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        // A shear flow v_x = z - L/2 on top of random motion: the gas keeps colliding as it cools.
        const Vec3 x(a * (i + 0.5), a * (j + 0.5), a * (k + 0.5));
        const Vec3 v(x.z() - 0.5 * a * n + random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
        s.particles().add(sphere(id++, x, v));
      }
  s.boundaries().set_periodic_box(Vec3::Zero(), Vec3::Constant(a * n), {true, true, true});
  s.initialise();
  auto momentum = [&] {
    Vec3 p = Vec3::Zero();
    for (std::size_t i = 0; i < s.particles().size(); ++i) p += s.particles().mass[i] * s.particles().v[i];
    return p;
  };
  double scale = 0.0;
  for (std::size_t i = 0; i < s.particles().size(); ++i) scale += s.particles().mass[i] * s.particles().v[i].norm();
  const Vec3 p0 = momentum();
  double worst = 0.0;
  for (int k = 0; k < 20; ++k) {
    s.run(10000);
    worst = std::max(worst, (momentum() - p0).norm());
  }
  std::cout << "momentum over 2e5 steps: largest change " << worst << " of a total |p| " << scale << "\n";
  // Each step rounds every velocity once: a random walk of about 1e-16 |p| per particle-step.
  EXPECT_LT(worst, 1e-11 * scale);
  EXPECT_GT(s.statistics().touching_pairs, 0u);
}

}  // namespace
}  // namespace sfrdem::testing
