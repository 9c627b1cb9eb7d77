#pragma once
// Steady spot drift-diffusion on a structured 2D grid, for any drift field (docs/physics/sfr.md §3.2, §7):
//     div J = 0,   J = D1 rho - D grad rho
// Finite volumes on a Cartesian (x, z) or polar (r, theta) tensor grid, with exponentially fitted
// (Scharfetter-Gummel) face fluxes, exact for a uniform drift between two cell centres and stable at any
// cell Peclet number:
//     J_{i+1/2} = (D/h) [ B(-P) rho_i - B(P) rho_{i+1} ],   P = (D1 . n) h / D,   B(x) = x / (e^x - 1)
// Sides are walls (J.n = 0), inflows with a prescribed spot flux, outflows (spots leave with the drift,
// no diffusive flux), or periodic pairs. Without an outflow side the operator has a one-dimensional null
// space; the solution is then fixed by its total spot number. Solved by sparse LU (or BiCGSTAB with ILUT).
//
// The module's cross-check of the 1D and analytic results, and the route to geometries without a
// closed form.
#include <Eigen/Core>

#include <functional>
#include <vector>

namespace sfr {

enum class GridGeometry { cartesian, polar };
enum class SideCondition { wall, inflow, outflow, periodic };
enum class LinearSolver { sparse_lu, bicgstab };

struct GridSide {
  SideCondition condition = SideCondition::wall;
  // inflow only: the total spot flux into the domain through the part of this side between two values
  // of the coordinate along it (per unit depth; for a side of constant r the integral includes r dtheta).
  std::function<double(double from, double to)> inflow;
};

// Uniform flux density `density` into the domain on [lo, hi] of a straight side, zero elsewhere.
std::function<double(double, double)> uniform_inflow(double lo, double hi, double density);

struct DriftDiffusionProblem {
  GridGeometry geometry = GridGeometry::cartesian;
  std::vector<double> faces1;  // x or r, increasing
  std::vector<double> faces2;  // z or theta (rad), increasing
  // D1 at a point, both in Cartesian components (x, z) or (x, y) for the polar grid's plane.
  std::function<Eigen::Vector2d(const Eigen::Vector2d&)> drift;
  double diffusivity = 8.0;  // D = Ls^2 / 2dt
  GridSide low1, high1, low2, high2;
  double total_spots = 1.0;  // used only when no side is an outflow
  LinearSolver solver = LinearSolver::sparse_lu;
};

struct DriftDiffusionSolution {
  GridGeometry geometry = GridGeometry::cartesian;
  std::vector<double> faces1, faces2, centres1, centres2;
  Eigen::MatrixXd density;  // n1 x n2 cell values of rho
  Eigen::MatrixXd flux1;    // (n1+1) x n2: flux density across faces of constant coordinate 1, along +e1
  Eigen::MatrixXd flux2;    // n1 x (n2+1): the same for coordinate 2 (+e_z or +e_theta)
  double balance_residual = 0.0;  // max |net outflow| of a cell relative to the largest face transport

  std::size_t n1() const { return centres1.size(); }
  std::size_t n2() const { return centres2.size(); }
  // u* = -J at a cell centre, in the grid's coordinate components (from the mean of opposite faces).
  Eigen::Vector2d cell_velocity(std::size_t i, std::size_t j) const;
  // Total flux through the faces of constant coordinate 2 with index j (e.g. a horizontal line z = z_j),
  // per unit depth.
  double flux_through_row(std::size_t j) const;
};

DriftDiffusionSolution solve_drift_diffusion(const DriftDiffusionProblem& problem);

// Uniformly spaced faces: n cells on [lo, hi].
std::vector<double> uniform_faces(double lo, double hi, std::size_t n);

// The Bernoulli function x / (e^x - 1), accurate near 0 and for large |x|.
double bernoulli(double x);

}  // namespace sfr
