// Engine microbenchmarks, per particle, at several sizes so that cache effects show:
//   BM_NeighbourBuild   rebuild_neighbours(): re-sort by block and cell, Verlet lists, history carry-over
//   BM_ForceHooke/Hertz evaluate_forces() on a fixed dense state: pair forces and gravity (no walls),
//                       histories loaded by a few steps first and left untouched while timing
//   BM_Integration      steps on a contact-free configuration (spacing 1.5 d, no listed pairs, no
//                       gravity, at rest so that no rebuild is triggered): both half kicks, the drift,
//                       force clearing, the health tallies and the task graph's overhead. The engine
//                       does not expose a step without forces, so this is its integration cost.
//   BM_StepSettled      full steps on whole tiles of the settled packing with its walls (floor, x = +-20)
// Both take a third argument, steps: 1 times one step() per iteration, 10 one run(10), which begins
// each next step in the blocks' finishing tasks (one pass over the particles less).
//
// items_per_second is particle-steps (for BM_NeighbourBuild: particles rebuilt) per second;
// per_particle is the wall time per particle and step; bytes_per_particle and contacts_per_particle
// are the engine's own figures for the state. All timings are wall-clock (the engine runs threads).
//
// The dense state is LAMMPS's settled silo packing (11,000 spheres, 40 x 8 x ~31 d, periodic in y),
// tiled along y and cut to the lowest N particles. Its folder comes from --peers=PATH, else the
// SFRDEM_PEERS environment variable, else ../shared/peers beside the repository. Without it the
// benchmarks use a jittered simple cubic packing made here, and say so in their label.
#include "engine/simulation.hpp"
#include "io/lammps_files.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <iostream>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace sfrdem;
namespace fs = std::filesystem;

std::string g_peers;  // set by --peers=PATH

std::string peers_folder() {
  if (!g_peers.empty()) return g_peers;
  if (const char* env = std::getenv("SFRDEM_PEERS"); env && *env) return env;
  // bench/engine_bench.cpp -> the repository -> its sibling shared/peers
  const fs::path repo = fs::path(__FILE__).parent_path().parent_path();
  return (repo / ".." / "shared" / "peers").lexically_normal().string();
}

// A packing: particles, the periodic box and the walls that hold it.
struct Packing {
  std::vector<ParticleState> particles;
  Vec3 lo, hi;
  std::array<bool, 3> periodic{false, true, false};
  bool settled = false;  // true: the LAMMPS silo packing; false: the generated fallback
};

// The settled silo packing, loaded once; nullopt when the file is absent.
const std::optional<io::LammpsParticles>& silo_packing() {
  static const std::optional<io::LammpsParticles> loaded = []() -> std::optional<io::LammpsParticles> {
    const fs::path file = fs::path(peers_folder()) / "silo_settled.dump.gz";
    if (!fs::exists(file)) {
      std::cerr << "engine_bench: " << file.string()
                << " not found (set --peers=PATH or SFRDEM_PEERS); using a generated jittered cubic packing\n";
      return std::nullopt;
    }
    return io::read_lammps_dump(file.string());
  }();
  return loaded;
}

// N particles of the silo packing tiled along the periodic y axis (width 8 per tile), the lowest N kept.
Packing dense_packing(std::size_t n) {
  Packing out;
  if (const auto& silo = silo_packing()) {
    const double width = silo->box_hi.y() - silo->box_lo.y();
    const std::size_t per_tile = silo->particles.size();
    const std::size_t tiles = (n + per_tile - 1) / per_tile;
    std::vector<ParticleState> all;
    all.reserve(tiles * per_tile);
    for (std::size_t t = 0; t < tiles; ++t)
      for (ParticleState p : silo->particles) {
        p.x.y() += static_cast<double>(t) * width;
        p.id += t * per_tile;
        all.push_back(p);
      }
    std::stable_sort(all.begin(), all.end(), [](const ParticleState& a, const ParticleState& b) { return a.x.z() < b.x.z(); });
    all.resize(std::min(n, all.size()));
    out.particles = std::move(all);
    out.lo = Vec3(silo->box_lo.x(), silo->box_lo.y(), silo->box_lo.z());
    out.hi = Vec3(silo->box_hi.x(), silo->box_lo.y() + static_cast<double>(tiles) * width, silo->box_hi.z());
    out.settled = true;
    return out;
  }
  // Fallback: a simple cubic lattice of spacing 1 d in the same 40 d wide, y-periodic box, each site
  // jittered by up to 0.005 d: about half of the six nearest neighbours overlap (by at most 1 %).
  const int nx = 40, ny = 8;
  const std::size_t tile = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) * 32;  // 32 d high
  const int nyt = ny * static_cast<int>((n + tile - 1) / tile);
  const std::size_t per_layer = static_cast<std::size_t>(nx) * static_cast<std::size_t>(nyt);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> jitter(-0.005, 0.005);
  double top = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t iz = k / per_layer, iy = (k % per_layer) / nx, ix = k % nx;
    ParticleState p;
    p.id = k + 1;
    p.x = Vec3(-19.5 + static_cast<double>(ix) + jitter(rng), 0.5 + static_cast<double>(iy) + jitter(rng),
               0.5 + static_cast<double>(iz) + jitter(rng));
    p.radius = 0.5;
    p.mass = 1.0;
    top = std::max(top, p.x.z());
    out.particles.push_back(p);
  }
  out.lo = Vec3(-20.0, 0.0, -8.0);
  out.hi = Vec3(20.0, static_cast<double>(nyt), top + 8.0);
  return out;
}

// pair_style gran/hooke/history 2e5 NULL 50 NULL 0.5 1 (the peers' silo law), dt 1e-4, skin 0.1.
SimulationSettings settings_for(ContactLawKind law, int threads) {
  SimulationSettings s;
  s.law = law;
  const ContactCoefficients silbert{2e5, 2e5 * 2.0 / 7.0, 50.0, 25.0, 0.5};
  s.pair = law == ContactLawKind::hooke ? silbert : hertz_from_silbert(silbert, kPairReferenceHertzRadius);
  s.dt = 1e-4;
  s.gravity = Vec3(0.0, 0.0, -1.0);
  s.neighbor.skin = 0.1;
  s.threads = threads;
  return s;
}

Wall plane(const std::string& name, const Vec3& point, const Vec3& normal, const ContactCoefficients& c) {
  Wall w;
  w.name = name;
  PlaneWall p;
  p.point = point;
  p.normal = normal.normalized();
  w.shape = p;
  w.coefficients = c;
  return w;
}

std::unique_ptr<Simulation> make_dense(std::size_t n, ContactLawKind law, int threads, bool walls,
                                       std::string& label) {
  const Packing packing = dense_packing(n);
  SimulationSettings s = settings_for(law, threads);
  auto sim = std::make_unique<Simulation>(s);
  if (walls) {
    const ContactCoefficients silbert{2e5, 2e5 * 2.0 / 7.0, 50.0, 25.0, 0.5};
    const ContactCoefficients c = law == ContactLawKind::hooke ? silbert : hertz_from_silbert(silbert, kWallReferenceHertzRadius);
    sim->add_wall(plane("floor", Vec3(0, 0, 0), Vec3(0, 0, 1), c));
    sim->add_wall(plane("left", Vec3(-20, 0, 0), Vec3(1, 0, 0), c));
    sim->add_wall(plane("right", Vec3(20, 0, 0), Vec3(-1, 0, 0), c));
  }
  sim->particles().reserve(packing.particles.size());
  for (const ParticleState& p : packing.particles) sim->particles().add(p);
  sim->boundaries().set_periodic_box(packing.lo, packing.hi, packing.periodic);
  sim->initialise();
  label = packing.settled ? "settled silo packing" : "jittered cubic packing (no peers file)";
  return sim;
}

void report(benchmark::State& state, const Simulation& sim, std::size_t n, const std::string& label, int steps = 1) {
  const double particles = static_cast<double>(n);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n) * steps);
  state.counters["per_particle"] = benchmark::Counter(
      particles * steps, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["bytes_per_particle"] = static_cast<double>(sim.bytes_per_particle());
  state.counters["contacts_per_particle"] = 2.0 * static_cast<double>(sim.statistics().touching_pairs) / particles;
  state.counters["listed_per_particle"] = static_cast<double>(sim.statistics().listed_pairs) / particles;
  state.SetLabel(label);
}

// One timed iteration of the stepping benchmarks: step() once, or run(steps).
void advance(Simulation& sim, int steps) {
  if (steps == 1) sim.step();
  else sim.run(static_cast<std::uint64_t>(steps));
}

std::string stepping_label(int steps) { return steps == 1 ? "step()" : "run(" + std::to_string(steps) + ")"; }

void BM_NeighbourBuild(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::string label;
  auto sim = make_dense(n, ContactLawKind::hooke, static_cast<int>(state.range(1)), false, label);
  sim->run(20);  // load the tangential springs, so that the rebuild carries real histories
  for (auto _ : state) {
    sim->rebuild_neighbours();
    benchmark::ClobberMemory();
  }
  report(state, *sim, n, label);
}

template <ContactLawKind kLaw>
void BM_Force(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::string label;
  auto sim = make_dense(n, kLaw, static_cast<int>(state.range(1)), false, label);
  sim->run(20);  // load the tangential springs; evaluate_forces() then leaves them as they are
  for (auto _ : state) {
    sim->evaluate_forces();
    benchmark::ClobberMemory();
  }
  report(state, *sim, n, label);
}

void BM_Integration(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  SimulationSettings s = settings_for(ContactLawKind::hooke, static_cast<int>(state.range(1)));
  s.gravity = Vec3::Zero();
  auto sim = std::make_unique<Simulation>(s);
  // A cube-ish lattice of spacing 1.5 d: nothing within the 1.1 d interaction range.
  const int side = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(n))));
  for (std::size_t k = 0; k < n; ++k) {
    ParticleState p;
    p.id = k + 1;
    p.x = 1.5 * Vec3(static_cast<double>(k % side), static_cast<double>((k / side) % side),
                     static_cast<double>(k / (static_cast<std::size_t>(side) * side)));
    p.radius = 0.5;
    p.mass = 1.0;
    sim->particles().add(p);
  }
  sim->initialise();
  const int steps = static_cast<int>(state.range(2));
  const RunStatistics before = sim->statistics();
  for (auto _ : state) advance(*sim, steps);
  const RunStatistics& after = sim->statistics();
  const double particle_steps = static_cast<double>(after.particle_steps - before.particle_steps);
  if (particle_steps > 0) {
    // The engine's own split: first half (kick, drift, clearing) and the force pass with the second kick.
    state.counters["first_half_ns"] = 1e9 * (after.integrate_seconds - before.integrate_seconds) / particle_steps;
    state.counters["force_pass_ns"] = 1e9 * (after.force_seconds - before.force_seconds) / particle_steps;
  }
  state.counters["rebuilds"] = static_cast<double>(after.rebuilds - before.rebuilds);
  report(state, *sim, n, "contact-free lattice, " + stepping_label(steps), steps);
}

void BM_StepSettled(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::string label;
  if (!silo_packing()) {
    state.SkipWithError("needs the settled silo packing (--peers=PATH): the generated one is not at rest");
    return;
  }
  auto sim = make_dense(n, ContactLawKind::hooke, static_cast<int>(state.range(1)), true, label);
  sim->run(20);
  const int steps = static_cast<int>(state.range(2));
  const RunStatistics before = sim->statistics();
  for (auto _ : state) advance(*sim, steps);
  const RunStatistics& after = sim->statistics();
  const double particle_steps = static_cast<double>(after.particle_steps - before.particle_steps);
  if (particle_steps > 0) {
    state.counters["rebuild_ns"] = 1e9 * (after.rebuild_seconds - before.rebuild_seconds) / particle_steps;
    state.counters["first_half_ns"] = 1e9 * (after.integrate_seconds - before.integrate_seconds) / particle_steps;
    state.counters["force_pass_ns"] = 1e9 * (after.force_seconds - before.force_seconds) / particle_steps;
  }
  state.counters["rebuilds"] = static_cast<double>(after.rebuilds - before.rebuilds);
  report(state, *sim, n, label + ", walls, " + stepping_label(steps), steps);
}

void sizes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"particles", "threads"});
  for (int threads : {1, 2})
    for (int n : {4000, 32000, 128000}) b->Args({n, threads});
  b->UseRealTime()->Unit(benchmark::kMillisecond);
}

// The stepping benchmarks at the given sizes, 1 and 2 threads, by step() and by run(10).
void stepping_args(benchmark::internal::Benchmark* b, std::initializer_list<int> particle_counts) {
  b->ArgNames({"particles", "threads", "steps"});
  for (int steps : {1, 10})
    for (int threads : {1, 2})
      for (int n : particle_counts) b->Args({n, threads, steps});
  b->UseRealTime()->Unit(benchmark::kMillisecond);
}

void stepping_sizes(benchmark::internal::Benchmark* b) { stepping_args(b, {4000, 32000, 128000}); }

// Whole tiles of the silo packing (1, 3 and 12), so that the bed is the settled one, at rest: a bed
// cut lower is relieved of the weight above it and springs apart.
void tile_sizes(benchmark::internal::Benchmark* b) { stepping_args(b, {11000, 33000, 132000}); }

BENCHMARK(BM_NeighbourBuild)->Apply(sizes);
BENCHMARK(BM_Force<ContactLawKind::hooke>)->Name("BM_ForceHooke")->Apply(sizes);
BENCHMARK(BM_Force<ContactLawKind::hertz>)->Name("BM_ForceHertz")->Apply(sizes);
BENCHMARK(BM_Integration)->Apply(stepping_sizes);
BENCHMARK(BM_StepSettled)->Apply(tile_sizes);

}  // namespace

int main(int argc, char** argv) {
  // Our own flag first: Google Benchmark rejects flags it does not know.
  std::vector<char*> args;
  for (int k = 0; k < argc; ++k) {
    if (std::strncmp(argv[k], "--peers=", 8) == 0) g_peers = argv[k] + 8;
    else args.push_back(argv[k]);
  }
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 1;
  benchmark::AddCustomContext("dense_state", silo_packing() ? "settled silo packing from " + peers_folder()
                                                            : std::string("generated jittered cubic packing"));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
