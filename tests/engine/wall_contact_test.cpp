// Sphere-wall contacts: rolling friction, static overlaps and the orifice rim (docs/physics/dem.md §2.6, §2.8).
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace sfrdem::testing {
namespace {

TEST(WallContact, SlidingSphereEndsRollingAtFiveSevenths) {
  // A sphere launched without spin on a mu = 0.5 floor slides until v = omega R; with I = 2/5 m R^2,
  // angular momentum about the contact point gives v_final = 5/7 v0 (LAMMPS: 0.7151, a small spring
  // oscillation remains, so we allow 0.002).
  auto settings = hooke_settings();
  settings.gravity = Vec3(0, 0, -1);
  Simulation s(settings);
  auto p = sphere(1, Vec3(0, 0, 0.5 - 5e-6), Vec3(1.0, 0, 0));
  s.particles().add(p);
  s.add_wall(plane_wall(Vec3::Zero(), Vec3::UnitZ(), settings.pair, "floor"));
  s.initialise();
  for (int k = 0; k < 40000; ++k) s.step();  // sliding lasts 2 v0/(7 mu g) = 0.57 tau
  const double v = s.particles().v[0].x();
  const double spin = s.particles().omega[0].y() * 0.5;  // no slip: v_x = omega_y R
  EXPECT_NEAR(v, 5.0 / 7.0, 2e-3);
  EXPECT_NEAR(spin, 5.0 / 7.0, 4e-3);
}

// A sphere just touching a Hooke floor at z = 0 under gravity; `adjust` sets the floor's motion or state.
Simulation sphere_on_floor(const std::function<void(Wall&)>& adjust = [](Wall&) {}) {
  auto settings = hooke_settings();
  settings.gravity = Vec3(0, 0, -1);
  Simulation s(settings);
  s.particles().add(sphere(1, Vec3(0, 0, 0.5)));
  Wall floor = plane_wall(Vec3::Zero(), Vec3::UnitZ(), settings.pair, "floor");
  adjust(floor);
  s.add_wall(floor);
  return s;
}

TEST(WallContact, RestingSphereOverlapsFloorByWeightOverStiffness) {
  // Hooke: delta = m g / kn = 5e-6 d (LAMMPS: z = 0.499995). The damping settles the oscillation
  // within a few tenths of tau (e-folding time 2/gamma_n = 0.04 tau).
  Simulation s = sphere_on_floor();
  s.run(10000);
  EXPECT_NEAR(0.5 - s.particles().x[0].z(), 1.0 / 2e5, 1e-10);
}

TEST(WallContact, RestingSphereHertzOverlap) {
  // Silbert Hertz against a wall: m g = kn (delta/d)^(3/2) gives delta = 2.92e-4 d (docs/physics/dem.md §2.7).
  auto settings = hertz_settings();
  settings.gravity = Vec3(0, 0, -1);
  Simulation s(settings);
  // Hertz damping fades with the overlap (rate gamma_n sqrt(delta/d) ~ 1/tau here), so start close to
  // rest and let it settle for 20 tau.
  s.particles().add(sphere(1, Vec3(0, 0, 0.5 - 2.5e-4)));
  s.add_wall(plane_wall(Vec3::Zero(), Vec3::UnitZ(),
                        hertz_from_silbert({2e5, 2e5 * 2.0 / 7.0, 50.0, 0.0, 0.5}, kWallReferenceHertzRadius)));
  s.run(200000);
  EXPECT_NEAR(0.5 - s.particles().x[0].z(), std::pow(1.0 / 2e5, 2.0 / 3.0), 1e-8);
}

Wall slot_floor(const ContactCoefficients& c) {
  Wall w;
  w.name = "floor";
  PlaneWall p;
  p.hole = PlaneWall::Hole::slot;
  p.hole_half_width = 3.0;
  p.slot_across = Vec3::UnitX();
  w.shape = p;
  w.coefficients = c;
  return w;
}

TEST(WallContact, OrificeLetsCentredSphereThroughAndRimStopsOthers) {
  // docs/physics/dem.md §2.8 test 7: dropped above x = 0 the sphere falls through; above x = -10 and x = 3.2 it bounces.
  auto settings = hooke_settings();
  settings.gravity = Vec3(0, 0, -1);
  for (double x0 : {0.0, -10.0, 3.2}) {
    Simulation s(settings);
    s.particles().add(sphere(1, Vec3(x0, 0, 2.0)));
    s.add_wall(slot_floor(settings.pair));
    s.run(30000);  // 3 tau: enough to fall 4.5 d
    if (x0 == 0.0) EXPECT_LT(s.particles().x[0].z(), -1.0) << "x0 = " << x0;
    else EXPECT_GT(s.particles().x[0].z(), 0.4) << "x0 = " << x0;
  }
}

TEST(WallContact, RimPushesAlongTheLineFromTheEdge) {
  // A sphere resting on the rim at x = 3 with its centre over the hole is pushed away from the edge
  // line, not straight up: the force points from (3, 0) to the centre.
  auto settings = hooke_settings();
  Simulation s(settings);
  const Vec3 centre(2.8, 0.0, 0.4);  // 0.447 d from the edge: overlap 0.053
  s.particles().add(sphere(1, centre));
  s.add_wall(slot_floor(settings.pair));
  s.initialise();
  const Vec3 f = s.particles().f[0];
  const Vec3 expected_dir = (centre - Vec3(3.0, 0.0, 0.0)).normalized();
  EXPECT_NEAR(f.normalized().dot(expected_dir), 1.0, 1e-12);
  EXPECT_NEAR(f.norm(), settings.pair.kn * (0.5 - (centre - Vec3(3.0, 0.0, 0.0)).norm()), 1e-6);
}

TEST(WallContact, MovingWallReachesParticlesFarBeyondTheSkin) {
  // Each rebuild lists only the particles within one skin of a wall, so a wall that moves must force
  // rebuilds itself. A floor moving up at u = 1 meets a sphere at rest 2.5 d above it (the skin is
  // 0.1 d). In the wall's frame that is a sphere falling at 1 onto a floor at rest, which the scheme
  // reproduces exactly (Galilean invariance, to rounding), and that collision has e_n = 0.8398
  // (LAMMPS; within 1e-3 at this phase of contact start), so the sphere leaves at (1 + e_n) u.
  auto bounce = [](bool wall_moves) {
    auto settings = hooke_settings();
    Simulation s(settings);
    s.particles().add(sphere(1, Vec3(0, 0, 3.00003), wall_moves ? Vec3::Zero() : Vec3(0, 0, -1.0)));
    Wall floor = plane_wall(Vec3::Zero(), Vec3::UnitZ(), settings.pair, "floor");
    if (wall_moves) floor.motion.velocity = Vec3(0, 0, 1.0);
    s.add_wall(floor);
    s.run(30000);  // contact at t = 2.5 tau, lasting 70 steps
    if (wall_moves) {
      EXPECT_GT(s.statistics().rebuilds, 40u);  // 2.5 d at one rebuild per half skin
    }
    return s.particles().v[0].z();
  };
  const double moving = bounce(true), resting = bounce(false);
  EXPECT_NEAR(moving - 1.0, resting, 1e-9);
  EXPECT_NEAR(moving, 1.0 + 0.8398, 1e-3);
}

TEST(WallContact, FloorMovingUpCarriesSphereAtStaticOverlap) {
  // In the frame of a floor rising at u = 0.1 the sphere rests (after its bounces die out, ~1.3 tau)
  // at the static overlap m g / kn = 5e-6 d, measured from where the floor is at the end of the step.
  // A wall one step behind the particles would show up as u dt = 1e-5 d more. Measured: within
  // 2e-16 of m g / kn from 2 tau on (rounding of coordinates of order 1), so 1e-12 is ample.
  Simulation s = sphere_on_floor([](Wall& floor) { floor.motion.velocity = Vec3(0, 0, 0.1); });
  s.run(50000);
  const double floor_height = 0.1 * s.time();
  EXPECT_NEAR(0.5 - (s.particles().x[0].z() - floor_height), 1.0 / 2e5, 1e-12);
}

TEST(WallContact, WallEnabledAfterInitialiseTakesHold) {
  // Disabled, the floor lets the sphere fall freely (velocity Verlet is exact for constant g:
  // z drops by g t^2 / 2); enabled, it holds it at the static overlap m g / kn = 5e-6 d.
  Simulation s = sphere_on_floor([](Wall& floor) { floor.enabled = false; });
  s.run(100);
  EXPECT_NEAR(s.particles().x[0].z(), 0.5 - 0.5 * 0.01 * 0.01, 1e-12);
  EXPECT_THROW(s.wall(0), std::logic_error);  // after initialise() walls change only through setters
  s.set_wall_enabled(0, true);
  s.run(20000);
  EXPECT_NEAR(0.5 - s.particles().x[0].z(), 1.0 / 2e5, 1e-10);
}

}  // namespace
}  // namespace sfrdem::testing
