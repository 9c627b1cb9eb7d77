#include "sfr/profile_fits.hpp"

#include "sfr/parameter_error.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sfr {

namespace {

void check_profile(const Profile& profile) {
  if (profile.position.size() != profile.value.size()) {
    throw std::invalid_argument(std::string("profile '") + profile.quantity + "': position and value differ in length");
  }
}

std::string window_text(FitWindow window) {
  return std::string("[") + format_number(window.lo) + ", " + format_number(window.hi) + "]";
}

}  // namespace

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("fit_line: x and y differ in length");
  const auto n = static_cast<double>(x.size());
  if (x.size() < 2) throw std::invalid_argument("fit_line: needs at least two points");
  double mean_x = 0.0;
  double mean_y = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mean_x += x[i];
    mean_y += y[i];
  }
  mean_x /= n;
  mean_y /= n;
  // Centred sums keep the fit accurate when the abscissae sit far from zero (r ~ 50 d).
  double sxx = 0.0;
  double sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mean_x) * (x[i] - mean_x);
    sxy += (x[i] - mean_x) * (y[i] - mean_y);
  }
  if (!(sxx > 0.0)) throw std::invalid_argument("fit_line: needs two distinct abscissae");
  LineFit fit;
  fit.slope = sxy / sxx;
  fit.intercept = mean_y - fit.slope * mean_x;
  double squares = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double residual = y[i] - (fit.intercept + fit.slope * x[i]);
    squares += residual * residual;
  }
  fit.residual_rms = std::sqrt(squares / n);
  fit.points = x.size();
  return fit;
}

HalfWidthFit fit_half_width(const Profile& profile, FitWindow window, FitQuantity quantity, FitQuantity holds) {
  check_profile(profile);
  std::vector<double> x;
  std::vector<double> y;
  std::size_t skipped = 0;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const double r = profile.position[i];
    if (!window.contains(r)) continue;
    double v = profile.value[i];
    if (quantity != holds) v = quantity == FitQuantity::angular ? v / r : v * r;
    if (!(v > 0.0) || !std::isfinite(v)) {
      ++skipped;
      continue;
    }
    x.push_back(r);
    y.push_back(std::log(v));
  }
  if (x.size() < 2) {
    throw std::invalid_argument(std::string("fit_half_width: fewer than two positive points of '") + profile.quantity +
                                "' in the window " + window_text(window));
  }
  const LineFit line = fit_line(x, y);
  HalfWidthFit fit;
  fit.slope = line.slope;
  fit.intercept = line.intercept;
  fit.half_width = -std::numbers::ln2 / line.slope;
  fit.window = window;
  fit.points = x.size();
  fit.skipped = skipped;
  fit.residual_rms = line.residual_rms;
  fit.quantity = quantity;
  return fit;
}

namespace {

// The finite points of a profile inside a window.
struct WindowPoints {
  std::vector<double> x;
  std::vector<double> v;
};

WindowPoints finite_points_in(const Profile& profile, FitWindow window) {
  WindowPoints p;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    if (window.contains(profile.position[i]) && std::isfinite(profile.value[i])) {
      p.x.push_back(profile.position[i]);
      p.v.push_back(profile.value[i]);
    }
  }
  return p;
}

// The Gaussian's parameters (amplitude, log variance, centre: the log keeps the variance positive)
// from the moments of the positive part of the points.
Eigen::Vector3d gaussian_from_moments(const WindowPoints& p, std::optional<double> fixed_centre) {
  double total = 0.0;
  double first = 0.0;
  double peak = 0.0;
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    const double w = std::max(p.v[i], 0.0);
    total += w;
    first += w * p.x[i];
    peak = std::max(peak, p.v[i]);
  }
  if (!(total > 0.0)) throw std::invalid_argument("fit_gaussian: no positive values in the window");
  const double centre = fixed_centre ? *fixed_centre : first / total;
  double second = 0.0;
  for (std::size_t i = 0; i < p.x.size(); ++i) second += std::max(p.v[i], 0.0) * (p.x[i] - centre) * (p.x[i] - centre);
  return {peak, std::log(std::max(second / total, 1e-12)), centre};
}

// The residuals A exp(-(x - x0)^2 / (2 var)) - v at the parameters q, and their Jacobian in the
// `free` first parameters (2: the centre held, 3: all).
void gaussian_residuals(const WindowPoints& p, Eigen::Index free, const Eigen::Vector3d& q, Eigen::VectorXd& res,
                        Eigen::MatrixXd* jacobian) {
  const double variance = std::exp(q[1]);
  res.resize(static_cast<Eigen::Index>(p.x.size()));
  if (jacobian) jacobian->resize(static_cast<Eigen::Index>(p.x.size()), free);
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    const double d = p.x[i] - q[2];
    const double shape = std::exp(-0.5 * d * d / variance);
    res[row] = q[0] * shape - p.v[i];
    if (jacobian) {
      (*jacobian)(row, 0) = shape;
      (*jacobian)(row, 1) = q[0] * shape * 0.5 * d * d / variance;
      if (free == 3) (*jacobian)(row, 2) = q[0] * shape * d / variance;
    }
  }
}

struct LeastSquares {
  Eigen::Vector3d parameters;
  double cost = 0.0;  // the sum of squared residuals
  int iterations = 0;
  bool converged = false;
};

// Levenberg-Marquardt from `start`, at most 200 iterations of at most 40 damping attempts each.
LeastSquares fit_by_levenberg_marquardt(const WindowPoints& points, Eigen::Index free, Eigen::Vector3d start) {
  LeastSquares fit;
  Eigen::Vector3d& p = fit.parameters;
  p = start;
  Eigen::VectorXd res;
  Eigen::MatrixXd jacobian;
  gaussian_residuals(points, free, p, res, &jacobian);
  double cost = res.squaredNorm();
  double damping = 1e-3;
  for (fit.iterations = 1; fit.iterations <= 200; ++fit.iterations) {
    const Eigen::MatrixXd normal = jacobian.transpose() * jacobian;
    const Eigen::VectorXd gradient = jacobian.transpose() * res;
    bool accepted = false;
    double relative_step = 0.0;
    double previous_cost = cost;
    for (int attempt = 0; attempt < 40 && !accepted; ++attempt) {
      Eigen::MatrixXd damped = normal;
      damped.diagonal() += damping * normal.diagonal().cwiseMax(1e-300);
      const Eigen::VectorXd step = damped.ldlt().solve(-gradient);
      Eigen::Vector3d trial = p;
      trial.head(free) += step;
      Eigen::VectorXd trial_res;
      gaussian_residuals(points, free, trial, trial_res, nullptr);
      const double trial_cost = trial_res.squaredNorm();
      if (trial_cost <= cost) {
        relative_step = step.norm() / (p.head(free).norm() + 1e-300);
        p = trial;
        cost = trial_cost;
        damping = std::max(damping / 10.0, 1e-15);
        accepted = true;
      } else {
        damping *= 10.0;
      }
    }
    if (!accepted) {
      // No step lowers the cost any more: a minimum to rounding precision if the gradient vanishes there.
      fit.converged = gradient.norm() <= 1e-8 * std::sqrt(normal.diagonal().sum() * (cost + 1e-300)) + 1e-300;
      break;
    }
    gaussian_residuals(points, free, p, res, &jacobian);
    if (relative_step < 1e-12 || previous_cost - cost <= 1e-15 * previous_cost) {
      fit.converged = true;
      break;
    }
  }
  fit.cost = cost;
  return fit;
}

}  // namespace

GaussianFit fit_gaussian(const Profile& profile, FitWindow window, std::optional<double> fixed_centre) {
  check_profile(profile);
  const WindowPoints points = finite_points_in(profile, window);
  const std::size_t parameters = fixed_centre ? 2 : 3;
  if (points.x.size() < parameters + 1) {
    throw std::invalid_argument(std::string("fit_gaussian: too few points of '") + profile.quantity + "' in the window " +
                                window_text(window));
  }
  const LeastSquares least = fit_by_levenberg_marquardt(points, static_cast<Eigen::Index>(parameters),
                                                        gaussian_from_moments(points, fixed_centre));
  GaussianFit fit;
  fit.iterations = least.iterations;
  fit.converged = least.converged;
  fit.amplitude = least.parameters[0];
  fit.variance = std::exp(least.parameters[1]);
  fit.centre = least.parameters[2];
  fit.window = window;
  fit.points = points.x.size();
  fit.residual_rms = std::sqrt(least.cost / static_cast<double>(points.x.size()));
  return fit;
}

MeanSquareWidth mean_square_width(const Profile& profile, FitWindow window, std::optional<double> fixed_centre) {
  check_profile(profile);
  double total = 0.0;
  double first = 0.0;
  std::size_t points = 0;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    if (!window.contains(profile.position[i])) continue;
    total += profile.value[i];
    first += profile.value[i] * profile.position[i];
    ++points;
  }
  if (points == 0 || total == 0.0) {
    throw std::invalid_argument(std::string("mean_square_width: no weight of '") + profile.quantity + "' in the window " +
                                window_text(window));
  }
  MeanSquareWidth out;
  out.centre = fixed_centre ? *fixed_centre : first / total;
  double second = 0.0;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    if (!window.contains(profile.position[i])) continue;
    const double d = profile.position[i] - out.centre;
    second += profile.value[i] * d * d;
  }
  out.width2 = second / total;
  const double dx = profile.size() >= 2 ? std::abs(profile.position[1] - profile.position[0]) : 1.0;
  out.total = total * dx;
  out.window = window;
  out.points = points;
  return out;
}

Profile to_angular(const Profile& linear, double scale) {
  Profile out = linear;
  for (std::size_t i = 0; i < out.size(); ++i) {
    out.value[i] = linear.value[i] * scale / linear.position[i];
    if (!out.uncertainty.empty()) out.uncertainty[i] = linear.uncertainty[i] * scale / linear.position[i];
  }
  return out;
}

Profile to_linear(const Profile& angular, double scale) {
  Profile out = angular;
  for (std::size_t i = 0; i < out.size(); ++i) {
    out.value[i] = angular.value[i] * angular.position[i] / scale;
    if (!out.uncertainty.empty()) out.uncertainty[i] = angular.uncertainty[i] * angular.position[i] / scale;
  }
  return out;
}

}  // namespace sfr
