#include "sfr/drift_diffusion_2d.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sfr {

double bernoulli(double x) {
  if (std::abs(x) < 1e-4) return 1.0 - 0.5 * x + x * x / 12.0;
  if (x > 700.0) return x * std::exp(-x);
  return x / std::expm1(x);
}

std::function<double(double, double)> uniform_inflow(double lo, double hi, double density) {
  return [lo, hi, density](double from, double to) {
    const double a = std::max(std::min(from, to), lo);
    const double b = std::min(std::max(from, to), hi);
    return b > a ? density * (b - a) : 0.0;
  };
}

std::vector<double> uniform_faces(double lo, double hi, std::size_t n) {
  std::vector<double> faces(n + 1);
  for (std::size_t i = 0; i <= n; ++i) faces[i] = lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n);
  faces.back() = hi;
  return faces;
}

namespace {

struct Grid {
  GridGeometry geometry;
  const std::vector<double>& f1;
  const std::vector<double>& f2;
  std::vector<double> c1, c2;
  bool periodic2;

  std::size_t n1() const { return c1.size(); }
  std::size_t n2() const { return c2.size(); }
  Eigen::Index index(std::size_t i, std::size_t j) const { return static_cast<Eigen::Index>(i + n1() * j); }

  Eigen::Vector2d point(double u1, double u2) const {
    if (geometry == GridGeometry::cartesian) return {u1, u2};
    return {u1 * std::cos(u2), u1 * std::sin(u2)};
  }
  // Unit vectors of the two coordinate directions at (u1, u2).
  Eigen::Vector2d e1(double u2) const {
    return geometry == GridGeometry::cartesian ? Eigen::Vector2d(1.0, 0.0) : Eigen::Vector2d(std::cos(u2), std::sin(u2));
  }
  Eigen::Vector2d e2(double u2) const {
    return geometry == GridGeometry::cartesian ? Eigen::Vector2d(0.0, 1.0)
                                               : Eigen::Vector2d(-std::sin(u2), std::cos(u2));
  }
  // Length of a face of constant coordinate 1 (at u1) spanning cell row j, and of constant 2 spanning i.
  double area1(double u1, std::size_t j) const {
    const double span = f2[j + 1] - f2[j];
    return geometry == GridGeometry::cartesian ? span : u1 * span;
  }
  double area2(std::size_t i) const { return f1[i + 1] - f1[i]; }
  double volume(std::size_t i, std::size_t j) const {
    const double span2 = f2[j + 1] - f2[j];
    if (geometry == GridGeometry::cartesian) return (f1[i + 1] - f1[i]) * span2;
    return 0.5 * (f1[i + 1] * f1[i + 1] - f1[i] * f1[i]) * span2;
  }
  // Distance between centres across a face of constant coordinate 2 (arc length at the cell radius).
  double metric2(std::size_t i) const { return geometry == GridGeometry::cartesian ? 1.0 : c1[i]; }
};

// Coefficients of a Scharfetter-Gummel flux J = a rho_left - b rho_right across one interior face.
struct FaceCoefficients {
  double left;
  double right;
};

FaceCoefficients scharfetter_gummel(double velocity, double distance, double diffusivity) {
  const double peclet = velocity * distance / diffusivity;
  const double scale = diffusivity / distance;
  return {scale * bernoulli(-peclet), scale * bernoulli(peclet)};
}

void check_faces(const std::vector<double>& faces, const char* name) {
  if (faces.size() < 2) throw std::invalid_argument(std::string("solve_drift_diffusion: ") + name + " needs two faces");
  for (std::size_t i = 1; i < faces.size(); ++i) {
    if (!(faces[i] > faces[i - 1])) {
      throw std::invalid_argument(std::string("solve_drift_diffusion: ") + name + " must increase strictly");
    }
  }
}

}  // namespace

Eigen::Vector2d DriftDiffusionSolution::cell_velocity(std::size_t i, std::size_t j) const {
  return {-0.5 * (flux1(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) +
                  flux1(static_cast<Eigen::Index>(i + 1), static_cast<Eigen::Index>(j))),
          -0.5 * (flux2(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) +
                  flux2(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j + 1)))};
}

double DriftDiffusionSolution::flux_through_row(std::size_t j) const {
  double total = 0.0;
  for (std::size_t i = 0; i < n1(); ++i) {
    total += flux2(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) * (faces1[i + 1] - faces1[i]);
  }
  return total;
}

namespace {

// Refuses a problem the discretisation cannot take; says whether coordinate 2 is periodic.
bool check_problem(const DriftDiffusionProblem& problem) {
  check_faces(problem.faces1, "faces1");
  check_faces(problem.faces2, "faces2");
  if (!problem.drift) throw std::invalid_argument("solve_drift_diffusion: no drift field");
  if (!(problem.diffusivity > 0.0)) throw std::invalid_argument("solve_drift_diffusion: diffusivity must be positive");
  if (problem.geometry == GridGeometry::polar && !(problem.faces1.front() > 0.0)) {
    throw std::invalid_argument("solve_drift_diffusion: a polar grid needs r > 0 (no cell at the axis)");
  }
  const bool periodic1 = problem.low1.condition == SideCondition::periodic;
  const bool periodic2 = problem.low2.condition == SideCondition::periodic;
  if (periodic1 != (problem.high1.condition == SideCondition::periodic) ||
      periodic2 != (problem.high2.condition == SideCondition::periodic)) {
    throw std::invalid_argument("solve_drift_diffusion: periodic sides come in pairs");
  }
  if (periodic1) throw std::invalid_argument("solve_drift_diffusion: only coordinate 2 may be periodic");
  return periodic2;
}

Grid make_grid(const DriftDiffusionProblem& problem, bool periodic2) {
  Grid grid{problem.geometry, problem.faces1, problem.faces2, {}, {}, periodic2};
  for (std::size_t i = 0; i + 1 < problem.faces1.size(); ++i) {
    grid.c1.push_back(0.5 * (problem.faces1[i] + problem.faces1[i + 1]));
  }
  for (std::size_t j = 0; j + 1 < problem.faces2.size(); ++j) {
    grid.c2.push_back(0.5 * (problem.faces2[j] + problem.faces2[j + 1]));
  }
  return grid;
}

// The discrete flux through every face, J = left rho_left - right rho_right, and what the inflow sides
// bring into their cells.
struct FaceTerms {
  Eigen::MatrixXd left1, right1;  // (n1+1) x n2: faces of constant coordinate 1
  Eigen::MatrixXd left2, right2;  // n1 x (n2+1): faces of constant coordinate 2
  Eigen::VectorXd source;         // per cell
  bool has_outflow = false;
  double total_inflow = 0.0;
};

// Face coefficients: interior (and periodic) faces get Scharfetter-Gummel pairs; outflow faces the
// upwind drift velocity; wall and inflow faces carry no rho-dependent flux.
FaceTerms face_terms(const DriftDiffusionProblem& problem, const Grid& grid) {
  const std::size_t n1 = grid.n1();
  const std::size_t n2 = grid.n2();
  const double D = problem.diffusivity;
  const double period2 = problem.faces2.back() - problem.faces2.front();
  const bool periodic2 = grid.periodic2;
  FaceTerms t;
  t.left1 = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n1 + 1), static_cast<Eigen::Index>(n2));
  t.right1 = t.left1;
  t.left2 = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n1), static_cast<Eigen::Index>(n2 + 1));
  t.right2 = t.left2;
  t.source = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n1 * n2));

  for (std::size_t j = 0; j < n2; ++j) {
    const double u2 = grid.c2[j];
    for (std::size_t f = 0; f <= n1; ++f) {
      const double u1 = problem.faces1[f];
      const auto fi = static_cast<Eigen::Index>(f);
      const auto fj = static_cast<Eigen::Index>(j);
      const auto normal_drift_at = [&] { return problem.drift(grid.point(u1, u2)).dot(grid.e1(u2)); };
      if (f > 0 && f < n1) {
        const double normal_drift = normal_drift_at();
        const FaceCoefficients c = scharfetter_gummel(normal_drift, grid.c1[f] - grid.c1[f - 1], D);
        t.left1(fi, fj) = c.left;
        t.right1(fi, fj) = c.right;
        continue;
      }
      const GridSide& side = f == 0 ? problem.low1 : problem.high1;
      const std::size_t cell = f == 0 ? 0 : n1 - 1;
      if (side.condition == SideCondition::outflow) {
        t.has_outflow = true;
        const double normal_drift = normal_drift_at();
        // J.e1 = (D1.e1) rho of the adjacent cell: the diffusive flux vanishes on an outflow side.
        (f == 0 ? t.right1(fi, fj) : t.left1(fi, fj)) = f == 0 ? -normal_drift : normal_drift;
      } else if (side.condition == SideCondition::inflow) {
        if (!side.inflow) throw std::invalid_argument("solve_drift_diffusion: inflow side without a flux function");
        const double q = side.inflow(problem.faces2[j], problem.faces2[j + 1]);
        t.source[grid.index(cell, j)] += q;
        t.total_inflow += q;
      }
    }
  }
  for (std::size_t i = 0; i < n1; ++i) {
    const double u1 = grid.c1[i];
    for (std::size_t f = 0; f <= n2; ++f) {
      const double u2 = problem.faces2[f];
      const auto fi = static_cast<Eigen::Index>(i);
      const auto fj = static_cast<Eigen::Index>(f);
      const auto normal_drift_at = [&] { return problem.drift(grid.point(u1, u2)).dot(grid.e2(u2)); };
      const bool interior = f > 0 && f < n2;
      if (interior || (periodic2 && f == 0)) {
        const double normal_drift = normal_drift_at();
        // Distance between the centres on either side (across the seam for a periodic pair).
        const double gap = interior ? grid.c2[f] - grid.c2[f - 1] : grid.c2[0] + period2 - grid.c2[n2 - 1];
        const FaceCoefficients c = scharfetter_gummel(normal_drift, gap * grid.metric2(i), D);
        t.left2(fi, fj) = c.left;
        t.right2(fi, fj) = c.right;
        continue;
      }
      if (periodic2) continue;  // f == n2 is the same face as f == 0
      const GridSide& side = f == 0 ? problem.low2 : problem.high2;
      const std::size_t cell = f == 0 ? 0 : n2 - 1;
      if (side.condition == SideCondition::outflow) {
        t.has_outflow = true;
        const double normal_drift = normal_drift_at();
        (f == 0 ? t.right2(fi, fj) : t.left2(fi, fj)) = f == 0 ? -normal_drift : normal_drift;
      } else if (side.condition == SideCondition::inflow) {
        if (!side.inflow) throw std::invalid_argument("solve_drift_diffusion: inflow side without a flux function");
        const double q = side.inflow(problem.faces1[i], problem.faces1[i + 1]);
        t.source[grid.index(i, cell)] += q;
        t.total_inflow += q;
      }
    }
  }
  return t;
}

// Cell balance: sum over faces of (outward flux x face length) = inflow.
Eigen::SparseMatrix<double> balance_matrix(const DriftDiffusionProblem& problem, const Grid& grid, const FaceTerms& t) {
  const std::size_t n1 = grid.n1();
  const std::size_t n2 = grid.n2();
  const bool periodic2 = grid.periodic2;
  const std::size_t unknowns = n1 * n2;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(unknowns * 5);
  const auto add = [&](Eigen::Index row, Eigen::Index column, double value) {
    if (value != 0.0) entries.emplace_back(row, column, value);
  };
  for (std::size_t j = 0; j < n2; ++j) {
    for (std::size_t i = 0; i < n1; ++i) {
      const Eigen::Index row = grid.index(i, j);
      const auto ii = static_cast<Eigen::Index>(i);
      const auto jj = static_cast<Eigen::Index>(j);
      // Faces of constant coordinate 1: low face f = i (flux enters along +e1), high face f = i+1.
      const double area_low = grid.area1(problem.faces1[i], j);
      const double area_high = grid.area1(problem.faces1[i + 1], j);
      // Outward through the high face: J = left rho_i - right rho_{i+1}.
      add(row, row, area_high * t.left1(ii + 1, jj));
      if (i + 1 < n1) add(row, grid.index(i + 1, j), -area_high * t.right1(ii + 1, jj));
      // Outward through the low face: -J = -(left rho_{i-1} - right rho_i).
      add(row, row, area_low * t.right1(ii, jj));
      if (i > 0) add(row, grid.index(i - 1, j), -area_low * t.left1(ii, jj));
      // Faces of constant coordinate 2.
      const double area2 = grid.area2(i);
      const std::size_t high_face = j + 1 == n2 && periodic2 ? 0 : j + 1;
      const std::size_t up = j + 1 < n2 ? j + 1 : 0;
      const std::size_t down = j > 0 ? j - 1 : n2 - 1;
      add(row, row, area2 * t.left2(ii, static_cast<Eigen::Index>(high_face)));
      if (j + 1 < n2 || periodic2) add(row, grid.index(i, up), -area2 * t.right2(ii, static_cast<Eigen::Index>(high_face)));
      add(row, row, area2 * t.right2(ii, jj));
      if (j > 0 || periodic2) add(row, grid.index(i, down), -area2 * t.left2(ii, jj));
    }
  }
  Eigen::SparseMatrix<double> matrix(static_cast<Eigen::Index>(unknowns), static_cast<Eigen::Index>(unknowns));
  matrix.setFromTriplets(entries.begin(), entries.end());
  return matrix;
}

// x with a x = b, and optionally `second` with a second = second_rhs from the same factorisation.
Eigen::VectorXd solve_linear(LinearSolver solver, const Eigen::SparseMatrix<double>& a, const Eigen::VectorXd& b,
                             const Eigen::VectorXd* second_rhs, Eigen::VectorXd* second) {
  if (solver == LinearSolver::sparse_lu) {
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(a);
    if (lu.info() != Eigen::Success) throw std::runtime_error("solve_drift_diffusion: sparse LU failed");
    if (second) *second = lu.solve(*second_rhs);
    return Eigen::VectorXd(lu.solve(b));
  }
  Eigen::BiCGSTAB<Eigen::SparseMatrix<double>, Eigen::IncompleteLUT<double>> iterative;
  iterative.setTolerance(1e-13);
  iterative.setMaxIterations(20000);
  iterative.compute(a);
  if (second) *second = iterative.solve(*second_rhs);
  Eigen::VectorXd x = iterative.solve(b);
  if (iterative.info() != Eigen::Success) throw std::runtime_error("solve_drift_diffusion: BiCGSTAB did not converge");
  return x;
}

// The steady spot density: with an outflow side the balance alone; without one, spots are
// conserved, a steady state needs zero net inflow and is defined up to the null vector, which the
// total spot number fixes.
Eigen::VectorXd steady_density(const DriftDiffusionProblem& problem, const Grid& grid,
                               const Eigen::SparseMatrix<double>& matrix, const FaceTerms& t) {
  if (t.has_outflow) return solve_linear(problem.solver, matrix, t.source, nullptr, nullptr);
  double scale = 0.0;
  for (Eigen::Index k = 0; k < t.source.size(); ++k) scale += std::abs(t.source[k]);
  if (std::abs(t.total_inflow) > 1e-12 * std::max(scale, 1e-300)) {
    throw std::invalid_argument("solve_drift_diffusion: without an outflow side the inflows must sum to zero");
  }
  // Replace the balance of cell 0 by rho_0 = value: rho = particular + c null, c set by the total.
  Eigen::SparseMatrix<double> pinned = matrix;
  for (Eigen::Index k = 0; k < pinned.outerSize(); ++k) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(pinned, k); it; ++it) {
      if (it.row() == 0) it.valueRef() = it.col() == 0 ? 1.0 : 0.0;
    }
  }
  pinned.prune(0.0);
  pinned.coeffRef(0, 0) = 1.0;
  Eigen::VectorXd particular_rhs = t.source;
  particular_rhs[0] = 0.0;
  Eigen::VectorXd null_rhs = Eigen::VectorXd::Zero(t.source.size());
  null_rhs[0] = 1.0;
  Eigen::VectorXd null_vector;
  const Eigen::VectorXd particular = solve_linear(problem.solver, pinned, particular_rhs, &null_rhs, &null_vector);
  double spots_particular = 0.0;
  double spots_null = 0.0;
  for (std::size_t j = 0; j < grid.n2(); ++j) {
    for (std::size_t i = 0; i < grid.n1(); ++i) {
      spots_particular += particular[grid.index(i, j)] * grid.volume(i, j);
      spots_null += null_vector[grid.index(i, j)] * grid.volume(i, j);
    }
  }
  return particular + ((problem.total_spots - spots_particular) / spots_null) * null_vector;
}

// The flux densities of `rho` through every face into `out`; returns the largest one-sided transport
// through any face (drift or diffusion alone): the scale against which the net imbalance of a cell is
// judged, also when the net fluxes themselves vanish.
double face_fluxes(const DriftDiffusionProblem& problem, const Grid& grid, const FaceTerms& t,
                   const Eigen::VectorXd& rho, DriftDiffusionSolution& out) {
  const std::size_t n1 = grid.n1();
  const std::size_t n2 = grid.n2();
  const bool periodic2 = grid.periodic2;
  const auto value = [&](std::size_t i, std::size_t j) { return rho[grid.index(i, j)]; };
  out.flux1 = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n1 + 1), static_cast<Eigen::Index>(n2));
  out.flux2 = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n1), static_cast<Eigen::Index>(n2 + 1));
  double transport = 0.0;
  for (std::size_t j = 0; j < n2; ++j) {
    for (std::size_t f = 0; f <= n1; ++f) {
      const auto fi = static_cast<Eigen::Index>(f);
      const auto fj = static_cast<Eigen::Index>(j);
      const double from_left = f > 0 ? t.left1(fi, fj) * value(f - 1, j) : 0.0;
      const double from_right = f < n1 ? t.right1(fi, fj) * value(f, j) : 0.0;
      double flux = from_left - from_right;
      transport = std::max(transport, (std::abs(from_left) + std::abs(from_right)) * grid.area1(problem.faces1[f], j));
      const GridSide& side = f == 0 ? problem.low1 : problem.high1;
      if ((f == 0 || f == n1) && side.condition == SideCondition::inflow) {
        const double q = side.inflow(problem.faces2[j], problem.faces2[j + 1]) / grid.area1(problem.faces1[f], j);
        flux = f == 0 ? q : -q;
      }
      out.flux1(fi, fj) = flux;
    }
  }
  for (std::size_t i = 0; i < n1; ++i) {
    for (std::size_t f = 0; f <= n2; ++f) {
      const auto fi = static_cast<Eigen::Index>(i);
      const auto fj = static_cast<Eigen::Index>(f);
      double flux;
      if (periodic2 && (f == 0 || f == n2)) {
        const double from_left = t.left2(fi, 0) * value(i, n2 - 1);
        const double from_right = t.right2(fi, 0) * value(i, 0);
        flux = from_left - from_right;
        transport = std::max(transport, (std::abs(from_left) + std::abs(from_right)) * grid.area2(i));
      } else {
        const double from_left = f > 0 ? t.left2(fi, fj) * value(i, f - 1) : 0.0;
        const double from_right = f < n2 ? t.right2(fi, fj) * value(i, f) : 0.0;
        flux = from_left - from_right;
        transport = std::max(transport, (std::abs(from_left) + std::abs(from_right)) * grid.area2(i));
        const GridSide& side = f == 0 ? problem.low2 : problem.high2;
        if ((f == 0 || f == n2) && side.condition == SideCondition::inflow) {
          const double q = side.inflow(problem.faces1[i], problem.faces1[i + 1]) / grid.area2(i);
          flux = f == 0 ? q : -q;
        }
      }
      out.flux2(fi, fj) = flux;
    }
  }
  return transport;
}

// Discrete conservation check: the largest net outflow of a cell (inflow faces already carry their flux).
double worst_imbalance(const DriftDiffusionProblem& problem, const Grid& grid, const DriftDiffusionSolution& out) {
  double worst = 0.0;
  for (std::size_t j = 0; j < grid.n2(); ++j) {
    for (std::size_t i = 0; i < grid.n1(); ++i) {
      const auto ii = static_cast<Eigen::Index>(i);
      const auto jj = static_cast<Eigen::Index>(j);
      const double out1 = out.flux1(ii + 1, jj) * grid.area1(problem.faces1[i + 1], j) -
                          out.flux1(ii, jj) * grid.area1(problem.faces1[i], j);
      const double out2 = (out.flux2(ii, jj + 1) - out.flux2(ii, jj)) * grid.area2(i);
      worst = std::max(worst, std::abs(out1 + out2));
    }
  }
  return worst;
}

}  // namespace

DriftDiffusionSolution solve_drift_diffusion(const DriftDiffusionProblem& problem) {
  const Grid grid = make_grid(problem, check_problem(problem));
  const FaceTerms terms = face_terms(problem, grid);
  const Eigen::VectorXd rho = steady_density(problem, grid, balance_matrix(problem, grid, terms), terms);

  DriftDiffusionSolution out;
  out.geometry = problem.geometry;
  out.faces1 = problem.faces1;
  out.faces2 = problem.faces2;
  out.centres1 = grid.c1;
  out.centres2 = grid.c2;
  out.density.resize(static_cast<Eigen::Index>(grid.n1()), static_cast<Eigen::Index>(grid.n2()));
  for (std::size_t j = 0; j < grid.n2(); ++j) {
    for (std::size_t i = 0; i < grid.n1(); ++i) {
      out.density(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rho[grid.index(i, j)];
    }
  }
  const double transport = face_fluxes(problem, grid, terms, rho, out);
  const double worst = worst_imbalance(problem, grid, out);
  out.balance_residual = transport > 0.0 ? worst / transport : worst;
  return out;
}

}  // namespace sfr
