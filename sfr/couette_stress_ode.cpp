#include "sfr/couette_stress_ode.hpp"

#include "sfr/parameter_error.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sfr {

CouetteStressOde::CouetteStressOde(double phi, double r_in, double r_max, double relative_tolerance)
    : s_(std::sin(phi)), r_in_(r_in), r_max_(r_max) {
  if (!(phi > 0.0 && phi < std::numbers::pi / 2.0)) {
    throw ParameterError("phi", std::string("must lie in (0, pi/2) rad, got ") + format_number(phi));
  }
  if (!(r_in > 0.0 && r_max > r_in)) {
    throw ParameterError("r_max", std::string("must exceed r_in = ") + format_number(r_in) + ", got " + format_number(r_max));
  }
  const double psi_wall = std::numbers::pi / 4.0 + phi / 2.0;
  const Integrator integrator(relative_tolerance, relative_tolerance * r_in);
  const auto f = [this](double t, const Integrator::State& y) { return rhs(t, y); };
  // psi* decreases outward; psi* -> 0 only as r -> infinity, so stopping on r is always reached.
  nodes_ = integrator.integrate(f, psi_wall, Integrator::State(r_in, 0.0), 1e-12, -1e-3,
                                [r_max](double, const Integrator::State& y) { return y[0] >= r_max; });
  if (nodes_.back().y[0] < r_max) throw std::runtime_error("CouetteStressOde: did not reach r_max");
}

CouetteStressOde::Integrator::State CouetteStressOde::rhs(double psi_star, const Integrator::State& y) const {
  const double sin2 = std::sin(2.0 * psi_star);
  return {-y[0] * (s_ + std::cos(2.0 * psi_star)) / sin2, 2.0 * s_ / sin2};
}

CouetteStressOde::Value CouetteStressOde::at(double r) const {
  if (!(r >= r_in_ && r <= r_max_)) {
    throw std::domain_error(std::string("CouetteStressOde: r = ") + format_number(r) + " outside the integrated range");
  }
  // Nodes have increasing r; find the step that contains r.
  std::size_t k = 0;
  while (k + 1 < nodes_.size() && nodes_[k + 1].y[0] < r) ++k;
  const auto& start = nodes_[k];
  if (start.y[0] == r) return {start.t, start.y[1]};
  const double full = nodes_[k + 1].t - start.t;  // negative
  const auto f = [this](double t, const Integrator::State& y) { return rhs(t, y); };
  // r(h) increases monotonically with |h| on [0, |full|]: safeguarded Newton with the end-point slope.
  double lo = 0.0;
  double hi = full;
  double h = full * (r - start.y[0]) / (nodes_[k + 1].y[0] - start.y[0]);
  Integrator::State y = start.y;
  for (int iteration = 0; iteration < 100; ++iteration) {
    y = Integrator::step(f, start.t, start.y, h).y;
    const double mismatch = y[0] - r;
    if (std::abs(mismatch) <= 1e-15 * r) break;
    if (mismatch < 0.0) {
      lo = h;
    } else {
      hi = h;
    }
    const double slope = rhs(start.t + h, y)[0];
    double next = h - mismatch / slope;
    const bool inside = (next - lo) * (next - hi) < 0.0;
    if (!inside || !std::isfinite(next)) next = 0.5 * (lo + hi);
    if (next == h) break;
    h = next;
  }
  return {start.t + h, y[1]};
}

double CouetteStressOde::psi_star(double r) const { return at(r).psi_star; }

double CouetteStressOde::pressure(double r) const { return std::exp(at(r).log_pressure); }

}  // namespace sfr
