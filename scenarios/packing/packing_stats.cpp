#include "scenarios/packing/packing_stats.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sfrdem::scenarios {

PackingStats packing_stats(const ParticleStore& p, double base_area, double z_floor) {
  PackingStats s;
  std::vector<double> slab_volume;
  double ke = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double dz = p.x[i].z() - z_floor;
    if (dz < 0.0) continue;
    const auto k = static_cast<std::size_t>(dz);
    if (k >= slab_volume.size()) slab_volume.resize(k + 1, 0.0);
    const double r = p.radius[i];
    slab_volume[k] += 4.0 / 3.0 * M_PI * r * r * r;
    ++s.particles;
    ke += 0.5 * p.mass[i] * p.v[i].squaredNorm() + 0.2 * p.mass[i] * r * r * p.omega[i].squaredNorm();
  }
  if (s.particles == 0 || base_area <= 0.0) return s;
  s.kinetic_energy_per_particle = ke / static_cast<double>(s.particles);
  std::vector<double> fraction(slab_volume.size());
  for (std::size_t k = 0; k < fraction.size(); ++k) fraction[k] = slab_volume[k] / base_area;
  // A first guess of the height from the densest slab, then the bulk from the middle of the bed.
  const double peak = *std::max_element(fraction.begin(), fraction.end());
  std::size_t top = fraction.size();
  while (top > 0 && fraction[top - 1] < 0.5 * peak) --top;
  const std::size_t lo = top / 5, hi = std::max(lo + 1, top * 4 / 5);
  double bulk = 0.0;
  for (std::size_t k = lo; k < hi; ++k) bulk += fraction[k];
  s.bulk_fraction = bulk / static_cast<double>(hi - lo);
  top = fraction.size();
  while (top > 0 && fraction[top - 1] < 0.5 * s.bulk_fraction) --top;
  // Interpolate within the top slab: its fill relative to the bulk gives the surface position.
  const double partial = top < fraction.size() ? fraction[top] / s.bulk_fraction : 0.0;
  s.bed_height = static_cast<double>(top) + std::clamp(partial, 0.0, 1.0);
  double total = 0.0;
  for (double v : slab_volume) total += v;
  s.mean_fraction = total / (base_area * s.bed_height);
  return s;
}

}  // namespace sfrdem::scenarios
