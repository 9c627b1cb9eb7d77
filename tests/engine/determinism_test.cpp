// Results are bit-for-bit the same for any thread count, either thread runtime and every CPU path, and
// whether a run is made of single steps or of one run() call (which begins each next step in the force
// pass).
#include "test_support.hpp"

#include "engine/random.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace sfrdem::testing {
namespace {

// A dense, jittered packing settling under gravity onto a floor, periodic in x and y, with a frozen
// bottom layer: many blocks, many contacts, histories and rebuilds.
Simulation dense_packing(int threads, ThreadRuntime runtime, Integrator integrator = Integrator::velocity_verlet,
                         CpuPath path = CpuPath::automatic, bool hooke = false) {
  auto settings = hooke ? hooke_settings() : hertz_settings();
  settings.cpu_path = path;
  settings.integrator = integrator;
  settings.gravity = Vec3(0.3, 0.0, -1.0);
  settings.threads = threads;
  settings.runtime = runtime;
  settings.neighbor.min_particles_per_block = 50;
  Simulation s(settings);
  Random random(3);
  std::uint64_t id = 1;
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 40; ++i) {
        const Vec3 x(0.5 + 1.02 * i + random.uniform(-0.01, 0.01), 0.5 + 1.0 * j, 0.5 + 0.99 * k);
        auto p = sphere(id++, x, Vec3(random.uniform(-0.5, 0.5), random.uniform(-0.5, 0.5), 0.0));
        if (k == 0) p.group = Group::frozen, p.v.setZero();
        s.particles().add(p);
      }
  s.boundaries().set_periodic_box(Vec3::Zero(), Vec3(40.8, 10.0, 20.0), {true, true, false});
  return s;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(T) * a.size()) == 0;
}

// The whole state a step carries to the next, bit for bit: particles (in slot order), their forces and
// torques, and the contact histories.
void expect_same_state(const Simulation& r, const Simulation& s, const std::string& label) {
  const auto& a = r.particles();
  const auto& b = s.particles();
  EXPECT_TRUE(same_bits(a.id, b.id)) << label;
  EXPECT_TRUE(same_bits(a.x, b.x)) << label;
  EXPECT_TRUE(same_bits(a.v, b.v)) << label;
  EXPECT_TRUE(same_bits(a.omega, b.omega)) << label;
  EXPECT_TRUE(same_bits(a.f, b.f)) << label;
  EXPECT_TRUE(same_bits(a.torque, b.torque)) << label;
  EXPECT_TRUE(same_bits(r.neighbors().shear, s.neighbors().shear)) << label;
}

TEST(Determinism, OneTwoAndFourThreadsAgreeBitForBit) {
  Simulation reference = dense_packing(1, ThreadRuntime::tbb);
  reference.run(1000);
  ASSERT_GT(reference.blocks().count, 4);
  ASSERT_GT(reference.statistics().touching_pairs, 1000u);
  for (auto runtime : {ThreadRuntime::tbb, ThreadRuntime::openmp})
    for (int threads : {1, 2, 4}) {
      Simulation s = dense_packing(threads, runtime);
      s.run(1000);
      expect_same_state(reference, s, std::to_string(threads) + " threads, " + thread_runtime_name(runtime));
    }
}

// Everything a step's force and finishing passes touch: frozen and driven particles (placed by the
// clock), a moving wall (its candidates and its histories), rebuilds and re-sorting (the driven group
// moves far enough).
Simulation moving_scene(Integrator integrator, int threads, CpuPath path = CpuPath::automatic, bool hooke = false) {
  Simulation s = dense_packing(threads, ThreadRuntime::tbb, integrator, path, hooke);
  for (std::size_t i = 0; i < s.particles().size(); i += 37) s.set_group(i, Group::driven);
  s.driven_motion().velocity = Vec3(0.5, 0.0, 0.0);
  s.driven_motion().angular_velocity = 0.2;
  s.driven_motion().centre = Vec3(20.4, 5.0, 0.0);
  Wall lid = plane_wall(Vec3(0.0, 0.0, 7.95), -Vec3::UnitZ(), s.settings().pair, "lid");
  lid.motion.velocity = Vec3(0.0, 0.0, -0.5);
  s.add_wall(lid);
  return s;
}

// run(n) begins each next step in the finishing task of each block; it must give the bits of n calls
// of step(), for both integrators and on 1 and 2 threads.
TEST(Determinism, RunAgreesWithSingleStepsBitForBit) {
  const auto scene = [](Integrator integrator, int threads) { return moving_scene(integrator, threads); };
  for (Integrator integrator : {Integrator::velocity_verlet, Integrator::symplectic_euler})
    for (int threads : {1, 2}) {
      Simulation stepped = scene(integrator, threads);
      Simulation ran = scene(integrator, threads);
      for (int k = 0; k < 600; ++k) stepped.step();
      ran.run(600);
      const std::string label = std::string(integrator_name(integrator)) + ", " + std::to_string(threads) + " threads";
      ASSERT_GT(ran.statistics().rebuilds, 3u) << label;
      ASSERT_GT(ran.statistics().wall_contacts, 10u) << label;
      EXPECT_EQ(stepped.time(), ran.time()) << label;
      EXPECT_EQ(stepped.statistics().rebuilds, ran.statistics().rebuilds) << label;
      expect_same_state(stepped, ran, label);
      EXPECT_EQ(stepped.elastic_energy(), ran.elastic_energy()) << label;
    }
}

// The hot loops are compiled once per instruction set and the CPU picks one (cpu_path.hpp); every path
// this machine has must give the baseline's bits, kinetic energy included (a settling phase stops on
// it), for both laws and on 2 threads.
TEST(Determinism, EveryCpuPathGivesTheBaselineBits) {
  const std::vector<CpuPath> paths = available_cpu_paths();
  ASSERT_EQ(paths.front(), CpuPath::baseline);
  std::string tried;
  for (const CpuPath p : paths) tried += std::string(" ") + cpu_path_name(p);
  ::testing::Test::RecordProperty("cpu_paths", tried);
  for (const bool hooke : {false, true}) {
    Simulation reference = moving_scene(Integrator::velocity_verlet, 2, CpuPath::baseline, hooke);
    reference.run(600);
    ASSERT_GT(reference.statistics().rebuilds, 3u);
    ASSERT_GT(reference.statistics().touching_pairs, 1000u);
    for (const CpuPath path : paths) {
      Simulation s = moving_scene(Integrator::velocity_verlet, 2, path, hooke);
      EXPECT_EQ(s.settings().cpu_path, path);
      s.run(600);
      const std::string label = std::string(cpu_path_name(path)) + (hooke ? ", Hooke" : ", Hertz");
      expect_same_state(reference, s, label);
      EXPECT_EQ(reference.last_health().kinetic_energy, s.last_health().kinetic_energy) << label;
      EXPECT_EQ(reference.statistics().rebuilds, s.statistics().rebuilds) << label;
    }
  }
}

// A simulation left on `automatic` runs a concrete path, the widest there is.
TEST(Determinism, AutomaticPathIsTheWidestAndUnknownOnesAreRefused) {
  EXPECT_EQ(Simulation{SimulationSettings{}}.settings().cpu_path, available_cpu_paths().back());
  EXPECT_THROW(parse_cpu_path("sse9"), std::invalid_argument);
  for (const CpuPath p : {CpuPath::avx2, CpuPath::avx512}) {
    SimulationSettings settings;
    settings.cpu_path = p;
    if (!cpu_path_available(p)) {
      EXPECT_THROW(Simulation{settings}, std::invalid_argument);
    }
  }
}

}  // namespace
}  // namespace sfrdem::testing
