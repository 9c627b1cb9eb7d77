// The general finite-volume drift-diffusion solver (docs/physics/sfr.md §7) against the exact silo and Couette
// solutions, with the observed order of convergence. Scharfetter-Gummel fluxes on smooth fields are
// second order; the errors compared are ratios taken away from the rough wall, where the square-root
// singularity of psi* would otherwise lower the order locally.
#include "sfr/couette_spot_density.hpp"
#include "sfr/couette_stress.hpp"
#include "sfr/drift.hpp"
#include "sfr/drift_diffusion_2d.hpp"
#include "sfr/silo_solution.hpp"
#include "sfr/silo_stress.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

constexpr double degree = std::numbers::pi / 180.0;

TEST(DriftDiffusion2D, ExponentialFittingIsExactForUniformDrift) {
  // One row, walls at both ends, uniform drift v: J = 0 gives rho ~ exp(v x / D) exactly at the centres.
  sfr::DriftDiffusionProblem problem;
  problem.faces1 = sfr::uniform_faces(0.0, 10.0, 7);
  problem.faces2 = sfr::uniform_faces(0.0, 1.0, 1);
  problem.drift = [](const Eigen::Vector2d&) { return Eigen::Vector2d(-3.0, 0.0); };
  problem.diffusivity = 2.0;
  const sfr::DriftDiffusionSolution solution = sfr::solve_drift_diffusion(problem);
  for (std::size_t i = 1; i < solution.n1(); ++i) {
    const double ratio = solution.density(static_cast<Eigen::Index>(i), 0) / solution.density(static_cast<Eigen::Index>(i - 1), 0);
    EXPECT_NEAR(ratio, std::exp(-3.0 * (solution.centres1[i] - solution.centres1[i - 1]) / 2.0), 1e-13);
  }
  double spots = 0.0;
  for (std::size_t i = 0; i < solution.n1(); ++i) spots += solution.density(static_cast<Eigen::Index>(i), 0) * 10.0 / 7.0;
  EXPECT_NEAR(spots, 1.0, 1e-13);  // the null space is fixed by the total spot number
  EXPECT_LT(solution.balance_residual, 1e-12);
}

struct SiloErrors {
  double width2;
  double profile;
};

SiloErrors silo_errors(double h, sfr::LinearSolver solver = sfr::LinearSolver::sparse_lu) {
  // Walls at +-30 d, orifice |x| < 3 d, outflow 40 d above the compared row (the outflow condition
  // perturbs the decaying modes by exp(-2 * 40 / Ls) ~ 2e-9 there).
  const double L = 30.0, a = 3.0, z = 10.0, top = 50.0, Ls = 4.0;
  const sfr::SiloStress stress(25.0 * degree, top);
  const sfr::DriftField drift(stress, {Ls, 1.0}, {});
  sfr::DriftDiffusionProblem problem;
  problem.faces1 = sfr::uniform_faces(-L, L, static_cast<std::size_t>(std::lround(2.0 * L / h)));
  problem.faces2 = sfr::uniform_faces(0.0, top, static_cast<std::size_t>(std::lround(top / h)));
  problem.drift = [&](const Eigen::Vector2d& x) { return drift.drift(x); };
  problem.diffusivity = Ls * Ls / 2.0;
  problem.low2.condition = sfr::SideCondition::inflow;
  problem.low2.inflow = sfr::uniform_inflow(-a, a, 1.0 / (2.0 * a));
  problem.high2.condition = sfr::SideCondition::outflow;
  problem.solver = solver;
  const sfr::DriftDiffusionSolution solution = sfr::solve_drift_diffusion(problem);
  EXPECT_LT(solution.balance_residual, 1e-10);
  const std::size_t row = static_cast<std::size_t>(std::lround(z / h));
  EXPECT_NEAR(solution.flux_through_row(row), 1.0, 1e-12);  // every row carries the orifice flux
  const sfr::SiloSpotSolution exact(L, a, {Ls, 1.0}, sfr::SiloEquation::full);
  double second = 0.0;
  double worst = 0.0;
  for (std::size_t i = 0; i < solution.n1(); ++i) {
    const double flux = solution.flux2(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(row));
    second += solution.centres1[i] * solution.centres1[i] * flux * h;
    worst = std::max(worst, std::abs(flux - exact.bin_velocity(solution.faces1[i], solution.faces1[i + 1], z)));
  }
  return {second - exact.mean_square_width(z), worst};
}

TEST(DriftDiffusion2D, ReproducesTheSiloAtSecondOrder) {
  const SiloErrors coarse = silo_errors(1.0);
  const SiloErrors medium = silo_errors(0.5);
  const SiloErrors fine = silo_errors(0.25);
  for (const auto& [e1, e2, e3] : {std::tuple{coarse.width2, medium.width2, fine.width2},
                                  std::tuple{coarse.profile, medium.profile, fine.profile}}) {
    EXPECT_NEAR(std::log2(std::abs(e1 / e2)), 2.0, 0.2);
    EXPECT_NEAR(std::log2(std::abs(e2 / e3)), 2.0, 0.2);
  }
  // The leading W^2 error is the midpoint rule on the orifice, -h^2/12, plus the curvature of the
  // profile; it stays below h^2/10.
  EXPECT_LT(std::abs(fine.width2), 0.1 * 0.25 * 0.25);
}

TEST(DriftDiffusion2D, IterativeSolverAgreesWithSparseLu) {
  const SiloErrors lu = silo_errors(1.0, sfr::LinearSolver::sparse_lu);
  const SiloErrors iterative = silo_errors(1.0, sfr::LinearSolver::bicgstab);
  EXPECT_NEAR(lu.width2, iterative.width2, 1e-8);
  EXPECT_NEAR(lu.profile, iterative.profile, 1e-10);
}

struct CouetteErrors {
  double log_density;
  double velocity;
};

CouetteErrors couette_errors(std::size_t radial_cells) {
  // Polar grid over the whole annulus, periodic in theta, walls at both radii: no outflow, so the
  // solution is fixed by its spot number. The drift comes from the Cartesian Couette stress field and
  // the general rule, independently of the 1D solution it is compared with.
  const double Ls = 4.0;
  const sfr::CouetteStress stress(25.0 * degree, 40.0);
  const sfr::CouetteStressField field(stress);
  const sfr::DriftField drift(field, {Ls, 1.0}, {});
  sfr::DriftDiffusionProblem problem;
  problem.geometry = sfr::GridGeometry::polar;
  problem.faces1 = sfr::uniform_faces(40.0, 60.0, radial_cells);
  problem.faces2 = sfr::uniform_faces(0.0, 2.0 * std::numbers::pi, 12);
  problem.drift = [&](const Eigen::Vector2d& x) { return drift.drift(x); };
  problem.diffusivity = Ls * Ls / 2.0;
  problem.low2.condition = problem.high2.condition = sfr::SideCondition::periodic;
  const sfr::DriftDiffusionSolution solution = sfr::solve_drift_diffusion(problem);
  EXPECT_LT(solution.balance_residual, 1e-9);
  const sfr::CouetteSpotDensity exact(stress, 60.0, {Ls, 1.0}, {});
  // Cells centred at 45 + h/2 and 55 + h/2.
  const std::size_t ia = radial_cells / 4;
  const std::size_t ib = 3 * radial_cells / 4;
  const double ra = solution.centres1[ia];
  const double rb = solution.centres1[ib];
  const auto column = static_cast<Eigen::Index>(5);
  const double fv_density = std::log(solution.density(static_cast<Eigen::Index>(ib), column) /
                                     solution.density(static_cast<Eigen::Index>(ia), column));
  // u*_theta = -J_theta, and the radial velocity vanishes.
  const double ua = solution.cell_velocity(ia, 5).y();
  const double ub = solution.cell_velocity(ib, 5).y();
  EXPECT_GT(ua, 0.0);
  EXPECT_NEAR(solution.cell_velocity(ia, 5).x(), 0.0, 1e-12 * ua);
  return {fv_density - (exact.log_density(rb) - exact.log_density(ra)),
          std::log(ub / ua) - std::log(exact.velocity(rb) / exact.velocity(ra))};
}

TEST(DriftDiffusion2D, ReproducesTheCouetteRadialProfileAtSecondOrder) {
  const CouetteErrors e20 = couette_errors(20);
  const CouetteErrors e40 = couette_errors(40);
  const CouetteErrors e80 = couette_errors(80);
  EXPECT_NEAR(std::log2(e20.log_density / e40.log_density), 2.0, 0.15);
  EXPECT_NEAR(std::log2(e40.log_density / e80.log_density), 2.0, 0.15);
  EXPECT_NEAR(std::log2(e20.velocity / e40.velocity), 2.0, 0.15);
  EXPECT_NEAR(std::log2(e40.velocity / e80.velocity), 2.0, 0.15);
  EXPECT_LT(std::abs(e80.velocity), 1e-5);  // ln U differs by ~1e-5 over ten decay lengths
}

TEST(DriftDiffusion2D, RejectsInconsistentProblems) {
  sfr::DriftDiffusionProblem problem;
  problem.faces1 = sfr::uniform_faces(0.0, 1.0, 4);
  problem.faces2 = sfr::uniform_faces(0.0, 1.0, 4);
  problem.drift = [](const Eigen::Vector2d&) { return Eigen::Vector2d::Zero(); };
  problem.low2.condition = sfr::SideCondition::inflow;
  problem.low2.inflow = sfr::uniform_inflow(0.0, 1.0, 1.0);
  EXPECT_THROW(sfr::solve_drift_diffusion(problem), std::invalid_argument);  // spots enter, none leave
  problem.low2 = {};
  problem.low1.condition = sfr::SideCondition::periodic;
  EXPECT_THROW(sfr::solve_drift_diffusion(problem), std::invalid_argument);  // unpaired periodic side
}

TEST(DriftDiffusion2D, BernoulliFunctionIsAccurateEverywhere) {
  for (double x : {-800.0, -30.0, -1.0, -1e-5, 0.0, 1e-7, 0.5, 20.0, 750.0}) {
    const double reference = x == 0.0 ? 1.0 : x / std::expm1(x);
    EXPECT_NEAR(sfr::bernoulli(x), reference, 1e-13 * std::max(1.0, std::abs(reference))) << x;
  }
  EXPECT_NEAR(sfr::bernoulli(-5.0) - sfr::bernoulli(5.0), 5.0, 1e-14);  // B(-x) - B(x) = x
}

}  // namespace
