// The box scene as a general scene: a rotating drum from JSON alone turns its bed as the physics
// says, a chute's frozen lattice base holds while the bed above it runs down the slope, and a box
// run stopped and resumed ends as if it had never stopped.
#include "scene_fixtures.hpp"
#include "scene_runner.hpp"

#include "io/lammps_files.hpp"
#include "scenarios/run/interrupt.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sfrdem::testing {
namespace {

namespace fs = std::filesystem;

// The dumps of a box run, in step order.
std::vector<std::string> dumps_of(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "dump")) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());  // zero-padded step numbers
  return files;
}

// The bed's tilt in degrees: the angle by which its centre of mass has turned about the drum's axis
// (y) from straight below it, positive towards -x. A bed that keeps its shape and is turned
// rigidly about the axis by theta has its centre of mass turned by theta, so this is the tilt of its
// free surface when the bed is a segment with a flat top (the rolling regime).
double tilt_degrees(const io::LammpsParticles& frame) {
  double x = 0.0, z = 0.0;
  for (const auto& p : frame.particles) {
    x += p.x.x();
    z += p.x.z();
  }
  return std::atan2(-x, -z) * 180.0 / M_PI;
}

double mean_tilt_after(const std::string& dir, double after_tau, double dt) {
  double sum = 0.0;
  int n = 0;
  for (const auto& file : dumps_of(dir)) {
    const auto frame = io::read_lammps_dump(file);
    if (static_cast<double>(frame.timestep) * dt < after_tau) continue;
    sum += tilt_degrees(frame);
    ++n;
  }
  EXPECT_GE(n, 10);
  return sum / n;
}

// The wall drags the bed up its rising side (the bottom of a drum turning at +omega about y moves
// towards -x) until it avalanches: its surface then stands at the dynamic angle of repose, which
// for frictional spheres is close to atan(mu_s), mu_s = 0.38 +- 0.05 the static friction of the
// mu(I) rheology of spheres with mu_p = 0.5 (GDR MiDi, Eur. Phys. J. E 14, 341, 2004), that is 18..24
// degrees, a few degrees more in the rolling regime: asserted 18..32 degrees. A frictionless wall
// pushes only along the radius, through the axis: it exerts no torque about it, and cannot turn the
// bed at all, which then only rocks about the bottom (asserted: its mean tilt within 3 degrees of 0).
TEST(BoxScene, ARotatingDrumTiltsItsBedToTheAngleOfReposeAndAFrictionlessOneCannot) {
  const double dt = 9.24e-4;
  const auto rough = run_scene(small_drum(0.8, 100.0), fresh_folder("drum-rough"));
  const auto smooth = run_scene(small_drum(0.0, 100.0), fresh_folder("drum-smooth"));
  const double rough_tilt = mean_tilt_after(rough.dir, 40.0, dt);
  const double smooth_tilt = mean_tilt_after(smooth.dir, 40.0, dt);
  EXPECT_GT(rough_tilt, 18.0);
  EXPECT_LT(rough_tilt, 32.0);
  EXPECT_LT(std::fabs(smooth_tilt), 3.0);
  EXPECT_EQ(rough.manifest["results"]["particles"], 605);
}

// A chute from JSON alone (examples/chute-small.json, smaller): the lattice's lowest layer is frozen
// as a rough base, gravity tilted by 26 degrees along +x. Over 0.3 tau the frozen sites keep their
// positions to the bit while the rest falls onto them and gains down-slope velocity: every mobile
// particle is pulled by g sin 26 along +x, and nothing pushes back along x but contacts.
TEST(BoxScene, AChutesFrozenLatticeBaseHoldsWhileTheBedRunsDownTheSlope) {
  const nlohmann::json chute = nlohmann::json::parse(R"({
    "scenario": "box",
    "box": {"lo": [0, 0, 0], "hi": [8, 6, 12], "periodic": [true, true, false]},
    "particles": {"source": "lattice",
                  "lattice": {"lo": [0, 0, 0], "hi": [8, 6, 5], "spacing": 1.2, "jitter": 0.1, "speed": 0.05,
                              "frozen_layers": 1}},
    "contact": {"law": "hooke", "kn": 2e5, "gamma_n": 50, "mu": 0.5},
    "gravity": [0.4384, 0, -0.8988],
    "time": {"dt": 1e-4},
    "run": {"steps": 3000},
    "output": {"thermo_every": 1000, "dump_every": 3000}
  })");
  const auto run = run_scene(chute, fresh_folder("chute"));
  const auto files = dumps_of(run.dir);
  ASSERT_EQ(files.size(), 2u);
  const auto first = io::read_lammps_dump(files.front()), last = io::read_lammps_dump(files.back());
  std::map<std::uint64_t, ParticleState> start;
  for (const auto& p : first.particles) start[p.id] = p;
  std::size_t frozen = 0, mobile = 0;
  double sum_vx = 0.0;
  for (const auto& p : last.particles) {
    const ParticleState& p0 = start.at(p.id);
    if (p0.x.z() < 1.0) {  // the lowest layer: sites at z = 0.5 +- 0.1
      ++frozen;
      EXPECT_EQ(p.x, p0.x) << "frozen particle " << p.id << " moved";
      EXPECT_EQ(p.v, Vec3::Zero());
    } else {
      ++mobile;
      sum_vx += p.v.x();
    }
  }
  EXPECT_EQ(frozen, 6u * 5u);  // (8 - 1) / 1.2 + 1 = 6 sites along x, 5 along y
  EXPECT_EQ(mobile, 3 * frozen);  // four layers up to z = 5
  // g sin 26 t = 0.132 d/tau after 0.3 tau, less what the contacts take (the lattice's gaps of 0.2 d
  // close within about 0.2 tau, so most of that time is free fall: measured 0.126); the initial
  // velocities average to zero within 0.05 / sqrt(3 mobile) = 0.003 d/tau.
  const double mean_vx = sum_vx / static_cast<double>(mobile);
  EXPECT_GT(mean_vx, 0.5 * 0.4384 * 0.3) << "mean v_x " << mean_vx;
  EXPECT_LT(mean_vx, 0.4384 * 0.3 + 0.01) << "mean v_x " << mean_vx;
}

TEST(BoxScene, StoppedAndResumedEndsAsIfNeverStopped) {
  const auto drum = small_drum(0.8, 14.0);
  const auto whole = run_scene(drum, fresh_folder("box-whole"));
  const std::string split = fresh_folder("box-split");
  EXPECT_THROW(run_scene(drum, split, 6.3), scenarios::Interrupted);
  run_scene(drum, split, INFINITY, /*resume=*/true, /*threads=*/2);
  EXPECT_EQ(read_text(split + "/thermo.csv"), read_text(whole.dir + "/thermo.csv"));
  const auto dumps = dumps_of(whole.dir);
  ASSERT_EQ(dumps_of(split).size(), dumps.size());
  EXPECT_EQ(read_text(dumps_of(split).back()), read_text(dumps.back())) << "the last dump, bit for bit";
  EXPECT_EQ(whole.manifest["results"]["steps"], std::llround(14.0 / 9.24e-4));
}

}  // namespace
}  // namespace sfrdem::testing
