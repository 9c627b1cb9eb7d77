// Elastic energy of the contact springs, for energy-balance checks and the stability map.
#include "engine/simulation.hpp"

#include <cmath>

namespace sfrdem {

namespace {
// Work stored by the normal spring F = kn f(delta) delta, f = 1 (Hooke) or sqrt(delta R) (Hertz).
double normal_spring_energy(ContactLawKind law, double kn, double overlap, double hertz_radius) {
  if (law == ContactLawKind::hooke) return 0.5 * kn * overlap * overlap;
  return 0.4 * kn * std::sqrt(hertz_radius) * overlap * overlap * std::sqrt(overlap);
}
}  // namespace

double Simulation::elastic_energy() const {
  const auto& p = particles_;
  const auto law = settings_.law;
  double energy = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::uint32_t e = list_.offset[i]; e < list_.offset[i + 1]; ++e) {
      const std::uint32_t j = NeighborList::slot_of(list_.partner[e]);
      const ImageTransform& t = boundaries_.transform(NeighborList::image_of(list_.partner[e]));
      const double r = (p.x[i] - t.apply(p.x[j])).norm();
      const double overlap = p.radius[i] + p.radius[j] - r;
      if (overlap <= 0.0) continue;
      const double rh = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
      energy += normal_spring_energy(law, settings_.pair.kn, overlap, rh) +
                0.5 * settings_.pair.kt * force_factor(law, overlap, rh) * list_.shear[e].squaredNorm();
    }
    for (const Wall& wall : walls_) {
      if (!wall.acts_on(p.group[i])) continue;
      WallContact c;
      const bool touching = std::visit(
          [&](const auto& shape) { return shape.find_contact(p.x[i], p.radius[i], wall.motion.velocity * time_, c); },
          wall.shape);
      if (!touching) continue;
      const auto& k = wall.coefficients;
      const Vec3& s = wall_shear_[i * wall_slots_ + wall.first_slot + c.slot];
      energy += normal_spring_energy(law, k.kn, c.geometry.overlap, c.geometry.hertz_radius) +
                0.5 * k.kt * force_factor(law, c.geometry.overlap, c.geometry.hertz_radius) * s.squaredNorm();
    }
  }
  return energy;
}

}  // namespace sfrdem
