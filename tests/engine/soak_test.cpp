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
// A plane shear cell, driven for 100 tau, books the drive's work as the dashpots' heat plus what the
// bed holds, to the integrator's second order.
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

// A plane shear cell: a frozen layer of spheres below, a driven layer above moving at `drive` along x,
// frictionless, damped mobile spheres between, periodic in x and y, no gravity.
Simulation shear_cell(SimulationSettings settings, double drive) {
  settings.gravity = Vec3::Zero();
  Simulation s(std::move(settings));
  Random random(11);
  const int n = 8, layers = 7;
  std::uint64_t id = 1;
  auto layer = [&](double z, Group group) {
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        s.set_group(s.particles().add(sphere(id++, Vec3(i + 0.5, j + 0.5, z))), group);
      }
  };
  layer(0.5, Group::frozen);
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        // Diameters 0.85..0.95 in layers 0.95 apart: no crystal for the walls to slide over.
        const Vec3 x(i + 0.5, j + 0.5, 1.475 + 0.95 * k);
        const Vec3 v(random.uniform(-0.5, 0.5), random.uniform(-0.5, 0.5), random.uniform(-0.5, 0.5));
        s.particles().add(sphere(id++, x, v, random.uniform(0.85, 0.95)));
      }
  layer(1.475 + 0.95 * (layers - 1) + 0.975, Group::driven);
  s.driven_motion().velocity = Vec3(drive, 0, 0);
  s.boundaries().set_periodic_box(Vec3::Zero(), Vec3(n, n, layers + 3.0), {true, true, false});
  s.initialise();
  return s;
}

// Power the normal dashpots draw, as velocity Verlet books it. The integrator changes a particle's
// kinetic energy over a step by exactly dt/2 f(n) . (v(n) + v(n+1/2))/2 + dt/2 f(n+1) . (v(n+1/2) +
// v(n+1))/2, so a force f(k) is booked against (v(k-1/2) + 2 v(k) + v(k+1/2))/4 = v(k), the full-step
// velocity; and the dashpot's force of step k was computed from the half-step velocity v(k-1/2) =
// v(k) - dt/2 f(k)/m. So its power is m_eff gamma_n f u(k-1/2) u(k) over the touching pairs, u the
// normal relative velocity (a frozen partner counts as infinitely heavy, as in the force loop). With
// mu = 0 and gamma_t = 0 this is all the contacts dissipate.
double dashpot_power(const Simulation& s) {
  const auto& p = s.particles();
  const auto& list = s.neighbors();
  const ContactCoefficients& c = s.settings().pair;
  double power = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::uint32_t e = list.offset[i]; e < list.offset[i + 1]; ++e) {
      const std::uint32_t j = NeighborList::slot_of(list.partner[e]);
      const Vec3 d = p.x[i] - s.boundaries().transform(NeighborList::image_of(list.partner[e])).apply(p.x[j]);
      const double r = d.norm(), overlap = p.radius[i] + p.radius[j] - r;
      if (overlap <= 0.0) continue;
      auto half_step_velocity = [&](std::uint32_t k) -> Vec3 {
        return p.group[k] == Group::mobile ? Vec3(p.v[k] - 0.5 * s.dt() * p.inv_mass[k] * p.f[k]) : p.v[k];
      };
      const double u_half = (half_step_velocity(static_cast<std::uint32_t>(i)) - half_step_velocity(j)).dot(d) / r;
      const double u_full = (p.v[i] - p.v[j]).dot(d) / r;
      double meff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
      if (p.group[i] == Group::frozen) meff = p.mass[j];
      if (p.group[j] == Group::frozen) meff = p.mass[i];
      const double rh = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
      power += meff * c.gamma_n * force_factor(s.settings().law, overlap, rh) * u_half * u_full;
    }
  return power;
}

struct ShearBooks {
  double work;      // done by the drive on the bed
  double heat;      // drawn by the dashpots
  double residual;  // work - heat - (change of the kinetic and elastic energy)
};

// Keeps the energy books of the shear cell over `duration`, step by step: the drive's work (minus the
// force the bed puts on the driven layer, times its velocity) and the dashpots' heat, summed over the
// steps (the trapezoid rule, whose end terms differ from the integrator's by one step's worth), and
// what the bed holds at the end.
ShearBooks shear_books(SimulationSettings settings, double dt, double duration) {
  settings.pair.mu = 0.0;
  settings.pair.gamma_t = 0.0;
  settings.dt = dt;
  const double drive = 1.0;
  Simulation s = shear_cell(settings, drive);
  const auto& p = s.particles();
  auto drive_power = [&] {
    double power = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.group[i] == Group::driven) power -= p.f[i].x() * drive;
    return power;
  };
  const double e0 = s.kinetic_energy() + s.elastic_energy();
  double power_before = drive_power(), heat_before = dashpot_power(s), work = 0.0, heat = 0.0;
  const auto steps = static_cast<std::uint64_t>(std::llround(duration / dt));
  for (std::uint64_t k = 0; k < steps; ++k) {
    s.step();
    const double power_now = drive_power(), heat_now = dashpot_power(s);
    work += 0.5 * dt * (power_before + power_now);
    heat += 0.5 * dt * (heat_before + heat_now);
    power_before = power_now;
    heat_before = heat_now;
  }
  const double stored = s.kinetic_energy() + s.elastic_energy() - e0;
  return {work, heat, work - heat - stored};
}

// The books' residual over 100 tau of shear at 0.05, 0.025 and 0.0125 t_c, printed with the work.
std::vector<ShearBooks> shear_books_at_three_steps(const SimulationSettings& settings) {
  const double tc = collision_scales(settings.law, settings.pair, 0.5, 0.25, 1.0).collision_time;
  std::vector<ShearBooks> books;
  for (double fraction : {0.05, 0.025, 0.0125}) {
    books.push_back(shear_books(settings, fraction * tc, 100.0));
    std::cout << law_name(settings.law) << " shear cell, 100 tau at dt = " << fraction << " t_c: drive's work "
              << books.back().work << ", heat " << books.back().heat << ", residual " << books.back().residual << "\n";
  }
  return books;
}

// Booked as the integrator books them, work and heat leave only velocity Verlet's own error: second
// order, a factor of 4 per halving of the step (asserted above 3, where first order gives 2), for the
// Hooke law (whose spring's force starts from zero at a contact's onset, its slope does not) and for
// Hertz alike.
void expect_second_order_books(const SimulationSettings& settings) {
  const auto books = shear_books_at_three_steps(settings);
  EXPECT_GT(books[0].work, 100.0);  // the drive works the bed (docs/reliability.md gives what it measured)
  EXPECT_LT(std::fabs(books[0].residual), 0.01 * books[0].work);
  EXPECT_GT(books[0].residual / books[1].residual, 3.0);
  EXPECT_GT(books[1].residual / books[2].residual, 3.0);
}

TEST(Soak, ADrivenHookeShearCellTurnsTheDrivesWorkIntoHeatToSecondOrder) {
  if (!soak_asked()) GTEST_SKIP() << "a soak test: set SFRDEM_SOAK=1 to run it";
  expect_second_order_books(hooke_settings());
}

TEST(Soak, ADrivenHertzShearCellTurnsTheDrivesWorkIntoHeatToSecondOrder) {
  if (!soak_asked()) GTEST_SKIP() << "a soak test: set SFRDEM_SOAK=1 to run it";
  expect_second_order_books(hertz_settings());
}

}  // namespace
}  // namespace sfrdem::testing
