// SFR prediction cost, in the units a comparison study thinks in: one Couette prediction (stress, spot
// density, raw profile, both wall hypotheses smoothed, six half-width fits) and one silo profile set
// (two heights, raw and smoothed binned profiles, widths, Gaussian fits). Targets: Couette < 10 ms,
// silo < 50 ms.
#include "sfr/couette_prediction.hpp"
#include "sfr/drift_diffusion_2d.hpp"
#include "sfr/silo_prediction.hpp"
#include "sfr/silo_stress.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

namespace {

void BM_CouettePrediction(benchmark::State& state) {
  sfr::CouetteParams params;  // thesis geometry, Ls = 4 d, phi = 25 deg, Gaussian sw = Ls/4, d/2 bins
  params.Ls = static_cast<double>(state.range(0));
  for (auto _ : state) {
    const sfr::CouettePrediction prediction = sfr::couette_prediction(params);
    benchmark::DoNotOptimize(prediction.half_width());
  }
  state.counters["profile_points"] = 40;
}
BENCHMARK(BM_CouettePrediction)->Arg(3)->Arg(4)->Unit(benchmark::kMillisecond);

void BM_CouettePredictionDisc(benchmark::State& state) {
  sfr::CouetteParams params;
  params.influence.kind = sfr::InfluenceKind::disc;
  for (auto _ : state) benchmark::DoNotOptimize(sfr::couette_prediction(params).half_width());
}
BENCHMARK(BM_CouettePredictionDisc)->Unit(benchmark::kMillisecond);

void BM_SiloPrediction(benchmark::State& state) {
  sfr::SiloParams params;  // walls at +-75 d, a = 3 d, heights 10 and 30 d, 1 d bins, full equation
  params.equation = state.range(0) == 0 ? sfr::SiloEquation::full : sfr::SiloEquation::parabolic;
  for (auto _ : state) {
    const sfr::SiloPrediction prediction = sfr::silo_prediction(params);
    benchmark::DoNotOptimize(prediction.heights.back().width2);
  }
  state.SetLabel(params.equation == sfr::SiloEquation::full ? "full" : "parabolic");
}
BENCHMARK(BM_SiloPrediction)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_DriftDiffusion2DSilo(benchmark::State& state) {
  // The general solver on the silo: 60 d x 50 d at h = 1/range d; reports unknowns per second.
  const double h = 1.0 / static_cast<double>(state.range(0));
  const sfr::SiloStress stress(25.0 * std::numbers::pi / 180.0, 50.0);
  const sfr::DriftField drift(stress, {4.0, 1.0}, {});
  sfr::DriftDiffusionProblem problem;
  problem.faces1 = sfr::uniform_faces(-30.0, 30.0, static_cast<std::size_t>(std::lround(60.0 / h)));
  problem.faces2 = sfr::uniform_faces(0.0, 50.0, static_cast<std::size_t>(std::lround(50.0 / h)));
  problem.drift = [&](const Eigen::Vector2d& x) { return drift.drift(x); };
  problem.diffusivity = 8.0;
  problem.low2.condition = sfr::SideCondition::inflow;
  problem.low2.inflow = sfr::uniform_inflow(-3.0, 3.0, 1.0 / 6.0);
  problem.high2.condition = sfr::SideCondition::outflow;
  for (auto _ : state) benchmark::DoNotOptimize(sfr::solve_drift_diffusion(problem).balance_residual);
  const double unknowns = static_cast<double>((problem.faces1.size() - 1) * (problem.faces2.size() - 1));
  state.counters["unknowns"] = unknowns;
  state.counters["unknowns_per_s"] = benchmark::Counter(unknowns, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_DriftDiffusion2DSilo)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
