#include "engine/contact_law.hpp"

#include <cmath>
#include <limits>

namespace sfrdem {

const char* law_name(ContactLawKind kind) { return kind == ContactLawKind::hooke ? "hooke" : "hertz"; }

ContactCoefficients hertz_from_silbert(const ContactCoefficients& s, double reference_hertz_radius) {
  const double scale = 1.0 / std::sqrt(reference_hertz_radius);
  return {s.kn * scale, s.kt * scale, s.gamma_n * scale, s.gamma_t * scale, s.mu};
}

CollisionScales collision_scales(ContactLawKind kind, const ContactCoefficients& c, double meff,
                                 double hertz_radius, double impact_speed) {
  if (kind == ContactLawKind::hooke) {
    const double omega0 = std::sqrt(c.kn / meff);
    const double beta = 0.5 * c.gamma_n;
    const double omega = std::sqrt(std::max(omega0 * omega0 - beta * beta, 0.0));
    const double tc = omega > 0 ? M_PI / omega : std::numeric_limits<double>::infinity();
    return {tc, std::exp(-beta * tc), 2.0 / omega0};
  }
  // F = K delta^(3/2) with K = kn sqrt(R): peak overlap from energy balance, and the duration
  // t_c = 2 (delta_max / v) * integral_0^1 (1 - x^(5/2))^(-1/2) dx = 2.94328 delta_max / v.
  const double K = c.kn * std::sqrt(hertz_radius);
  const double v = impact_speed;
  const double delta_max = std::pow(5.0 * meff * v * v / (4.0 * K), 0.4);
  const double integral = 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  const double tc = 2.0 * integral * delta_max / v;
  const double stiffness_at_peak = 1.5 * K * std::sqrt(delta_max);
  return {tc, std::numeric_limits<double>::quiet_NaN(), 2.0 / std::sqrt(stiffness_at_peak / meff)};
}

}  // namespace sfrdem
