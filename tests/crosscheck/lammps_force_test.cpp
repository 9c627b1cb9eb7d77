// Force-law cross-check with LAMMPS 20220106: the committed configurations of tests/data/lammps (made
// by tools/lammps_reference/make_reference.py, which runs Debian's `lmp`) are run by sfrdem with the
// same law, walls, frozen group and integrator, and every force and torque is compared at steps 0, 1,
// 10 and 50. The two codes do the same arithmetic in a different order, so they differ by rounding
// only: we require 1e-10 of the frame's largest force (or torque), far above rounding (~1e-15) and far
// below any modelling difference (a wrong factor, sign or branch shows at 1e-3 or more).
#include "engine/simulation.hpp"
#include "io/lammps_files.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace sfrdem {
namespace {

struct Variant {
  std::string scene;
  ContactLawKind law;
  int dampflag;
};

std::string data_path(const std::string& name) { return std::string(SFRDEM_TEST_DATA) + "/lammps/" + name; }

Wall plane(const Vec3& point, const Vec3& normal, const ContactCoefficients& c) {
  Wall w;
  PlaneWall p;
  p.point = point;
  p.normal = normal;
  w.shape = p;
  w.coefficients = c;
  return w;
}

Simulation build(const Variant& v) {
  SimulationSettings s;
  s.law = v.law;
  const double kn = v.law == ContactLawKind::hooke ? 2e5 : 4e5;
  const double gn = v.law == ContactLawKind::hooke ? 50.0 : 100.0;
  s.pair = {kn, kn * 2.0 / 7.0, gn, v.dampflag ? 0.5 * gn : 0.0, 0.5};
  s.dt = 1e-4;
  s.gravity = Vec3(0, 0, -1);
  s.neighbor.skin = 0.3;
  s.health.max_overlap_fraction = 0.5;  // the configuration is deliberately squeezed
  Simulation sim(s);
  ContactCoefficients wall = s.pair;
  wall.mu = 0.4;
  const io::LammpsParticles data = io::read_lammps_data(data_path(v.scene + ".data"));
  for (std::size_t k = 0; k < data.particles.size(); ++k) {
    ParticleState p = data.particles[k];
    if (data.type[k] == 2) p.group = Group::frozen;
    sim.particles().add(p);
  }
  if (v.scene == "box") {
    sim.boundaries().set_periodic_box(data.box_lo, data.box_hi, {true, false, false});
    sim.add_wall(plane(Vec3(0, 0, 0), Vec3::UnitY(), wall));
    sim.add_wall(plane(Vec3(0, 8, 0), -Vec3::UnitY(), wall));
  } else {
    Wall w;
    CylinderWall c;
    c.radius = 4.0;
    w.shape = c;
    w.coefficients = wall;
    sim.add_wall(w);
  }
  sim.add_wall(plane(Vec3::Zero(), Vec3::UnitZ(), wall));
  return sim;
}

void compare(const Simulation& sim, const io::DumpTable& ref, const std::string& label) {
  std::map<std::uint64_t, std::size_t> slot;
  for (std::size_t k = 0; k < sim.particles().size(); ++k) slot[sim.particles().id[k]] = k;
  ASSERT_EQ(ref.rows.size(), sim.particles().size()) << label;
  const int cid = ref.column("id"), cf = ref.column("fx"), ct = ref.column("tqx");
  double fmax = 0.0, tmax = 0.0;
  for (const auto& row : ref.rows)
    for (int a = 0; a < 3; ++a) {
      fmax = std::max(fmax, std::fabs(row[cf + a]));
      tmax = std::max(tmax, std::fabs(row[ct + a]));
    }
  ASSERT_GT(fmax, 100.0) << label << ": the reference should hold real contact forces";
  // At the set-up call (step 0) no history exists yet, so only tangential damping makes torques.
  if (ref.timestep > 0) {
    ASSERT_GT(tmax, 1.0) << label << ": and real torques";
  }
  double worst_f = 0.0, worst_t = 0.0;
  for (const auto& row : ref.rows) {
    const std::size_t i = slot.at(static_cast<std::uint64_t>(row[cid]));
    for (int a = 0; a < 3; ++a) {
      worst_f = std::max(worst_f, std::fabs(sim.particles().f[i][a] - row[cf + a]));
      worst_t = std::max(worst_t, std::fabs(sim.particles().torque[i][a] - row[ct + a]));
    }
  }
  EXPECT_LE(worst_f, 1e-10 * fmax) << label << ": largest force difference " << worst_f << " of " << fmax;
  EXPECT_LE(worst_t, 1e-10 * std::max(tmax, 1e-300)) << label << ": largest torque difference " << worst_t << " of " << tmax;
}

class LammpsForces : public ::testing::TestWithParam<Variant> {};

TEST_P(LammpsForces, AgreeAtEveryDumpedStep) {
  const Variant v = GetParam();
  const std::string name = v.scene + "_" + law_name(v.law) + "_damp" + std::to_string(v.dampflag);
  const auto frames = io::read_lammps_dump_tables(data_path(name + ".dump.gz"));
  ASSERT_EQ(frames.size(), 4u);
  Simulation sim = build(v);
  sim.initialise();
  for (const auto& frame : frames) {
    while (static_cast<long long>(sim.step_count()) < frame.timestep) sim.step();
    compare(sim, frame, name + " step " + std::to_string(frame.timestep));
  }
  EXPECT_GT(sim.statistics().wall_contacts, 10u);
}

INSTANTIATE_TEST_SUITE_P(
    AllLawsAndDamping, LammpsForces,
    ::testing::Values(Variant{"box", ContactLawKind::hooke, 0}, Variant{"box", ContactLawKind::hooke, 1},
                      Variant{"box", ContactLawKind::hertz, 0}, Variant{"box", ContactLawKind::hertz, 1},
                      Variant{"cylinder", ContactLawKind::hooke, 0}, Variant{"cylinder", ContactLawKind::hooke, 1},
                      Variant{"cylinder", ContactLawKind::hertz, 0}, Variant{"cylinder", ContactLawKind::hertz, 1}),
    [](const auto& info) {
      return info.param.scene + "_" + law_name(info.param.law) + "_damp" + std::to_string(info.param.dampflag);
    });

}  // namespace
}  // namespace sfrdem
