#pragma once
// The Dormand-Prince 5(4) explicit Runge-Kutta pair with adaptive step control, for small fixed-size
// systems y' = f(t, y). Steps may run backwards (t_end < t_start).
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace sfr {

template <int N>
class DormandPrince {
 public:
  using State = Eigen::Matrix<double, N, 1>;

  struct Step {
    State y;      // fifth-order solution at t + h
    State error;  // difference between the fifth- and fourth-order solutions
  };

  struct Node {
    double t;
    State y;
  };

  DormandPrince(double relative_tolerance, double absolute_tolerance)
      : rtol_(relative_tolerance), atol_(absolute_tolerance) {}

  // One step of size h from (t, y).
  template <class Rhs>
  static Step step(const Rhs& f, double t, const State& y, double h) {
    const State k1 = f(t, y);
    const State k2 = f(t + h / 5.0, y + h * (k1 / 5.0));
    const State k3 = f(t + 3.0 * h / 10.0, y + h * (3.0 / 40.0 * k1 + 9.0 / 40.0 * k2));
    const State k4 = f(t + 4.0 * h / 5.0, y + h * (44.0 / 45.0 * k1 - 56.0 / 15.0 * k2 + 32.0 / 9.0 * k3));
    const State k5 = f(t + 8.0 * h / 9.0, y + h * (19372.0 / 6561.0 * k1 - 25360.0 / 2187.0 * k2 +
                                                   64448.0 / 6561.0 * k3 - 212.0 / 729.0 * k4));
    const State k6 = f(t + h, y + h * (9017.0 / 3168.0 * k1 - 355.0 / 33.0 * k2 + 46732.0 / 5247.0 * k3 +
                                       49.0 / 176.0 * k4 - 5103.0 / 18656.0 * k5));
    const State y5 = y + h * (35.0 / 384.0 * k1 + 500.0 / 1113.0 * k3 + 125.0 / 192.0 * k4 -
                              2187.0 / 6784.0 * k5 + 11.0 / 84.0 * k6);
    const State k7 = f(t + h, y5);
    const State error = h * (71.0 / 57600.0 * k1 - 71.0 / 16695.0 * k3 + 71.0 / 1920.0 * k4 -
                             17253.0 / 339200.0 * k5 + 22.0 / 525.0 * k6 - 1.0 / 40.0 * k7);
    return {y5, error};
  }

  // Integrates from (t0, y0) towards t_end and returns every accepted node (the first is (t0, y0)).
  // `stop(t, y)` may end the integration early once it returns true (the node that triggered it is kept).
  template <class Rhs, class Stop>
  std::vector<Node> integrate(const Rhs& f, double t0, const State& y0, double t_end, double first_step,
                              const Stop& stop) const {
    std::vector<Node> nodes{{t0, y0}};
    const double direction = t_end >= t0 ? 1.0 : -1.0;
    double h = direction * std::abs(first_step);
    double t = t0;
    State y = y0;
    for (int attempts = 0; attempts < 1000000; ++attempts) {
      if (direction * (t_end - t) <= 0.0 || stop(t, y)) return nodes;
      if (direction * (t + h - t_end) > 0.0) h = t_end - t;
      const Step trial = step(f, t, y, h);
      double norm = 0.0;
      for (int i = 0; i < y.size(); ++i) {
        const double scale = atol_ + rtol_ * std::max(std::abs(y[i]), std::abs(trial.y[i]));
        norm += (trial.error[i] / scale) * (trial.error[i] / scale);
      }
      norm = std::sqrt(norm / static_cast<double>(y.size()));
      if (norm <= 1.0) {
        t += h;
        y = trial.y;
        nodes.push_back({t, y});
      }
      const double factor = norm > 0.0 ? 0.9 * std::pow(norm, -0.2) : 5.0;
      h *= std::clamp(factor, 0.2, 5.0);
    }
    throw std::runtime_error("DormandPrince: step limit reached");
  }

 private:
  double rtol_;
  double atol_;
};

}  // namespace sfr
