#pragma once
// The Couette stress by integrating its ODE (docs/physics/sfr.md §5.3) rather than by the closed form: the
// independent cross-check of couette_stress.hpp.
//
// In r the system is singular at the fully rough wall (d psi*/dr is infinite there), so it is integrated
// with psi* as the independent variable (docs/physics/sfr.md §7 option 2), which is regular:
//     dr/dpsi* = -r (s + cos 2psi*) / sin 2psi*,    d eta/dpsi* = 2 s / sin 2psi*,   eta = ln(p/p_in)
// from (psi*_w, r_in, 0) downwards with adaptive Dormand-Prince 5(4). Values at a given r are found by
// re-taking the single step that lands exactly on r, so they carry the integrator's own accuracy.
#include "sfr/dormand_prince.hpp"

#include <vector>

namespace sfr {

class CouetteStressOde {
 public:
  // phi in rad; the solution covers r_in <= r <= r_max.
  CouetteStressOde(double phi, double r_in, double r_max, double relative_tolerance = 1e-12);

  double psi_star(double r) const;
  double pressure(double r) const;  // p/p_in
  std::size_t step_count() const { return nodes_.size() - 1; }

 private:
  using Integrator = DormandPrince<2>;
  struct Value {
    double psi_star;
    double log_pressure;
  };
  Value at(double r) const;
  Integrator::State rhs(double psi_star, const Integrator::State& y) const;

  double s_;
  double r_in_;
  double r_max_;
  std::vector<Integrator::Node> nodes_;  // t = psi*, y = (r, eta)
};

}  // namespace sfr
