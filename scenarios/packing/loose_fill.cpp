#include "scenarios/packing/loose_fill.hpp"

#include "engine/random.hpp"
#include "scenarios/packing/sphere_placer.hpp"

#include <cmath>
#include <stdexcept>

namespace sfrdem::scenarios {

std::vector<ParticleState> loose_fill(const LooseFillSettings& s) {
  if (!(s.packing_fraction > 0.0 && s.packing_fraction < 0.35))
    throw std::invalid_argument("loose packing fraction must lie in (0, 0.35)");
  const double d = s.diameter;
  const double volume_each = M_PI / 6.0 * d * d * d;
  FillRegion region = s.region;
  region.z_hi = region.z_lo + static_cast<double>(s.count) * volume_each / (s.packing_fraction * region.base_area()) + d;
  SpherePlacer placer(d);
  if (region.periodic_y) placer.set_periodic_y(region.y_lo, region.y_hi - region.y_lo);
  Random random(s.seed);
  std::vector<ParticleState> out;
  out.reserve(s.count);
  const double mass = s.density * volume_each;
  // At a fraction of 0.3, about two thirds of random trials succeed; a million failures in a row
  // means the region cannot hold the spheres.
  std::uint64_t failures = 0;
  while (out.size() < s.count) {
    const Vec3 x = region.random_point(random, 0.5 * d);
    if (!placer.free_at(x)) {
      if (++failures > 1000000) throw std::invalid_argument("the region cannot hold the requested particles");
      continue;
    }
    failures = 0;
    placer.add(x);
    ParticleState p;
    p.id = out.size() + 1;
    p.x = x;
    p.radius = 0.5 * d;
    p.mass = mass;
    out.push_back(p);
  }
  return out;
}

}  // namespace sfrdem::scenarios
