#pragma once
// The region a packing fills: a box (the silo) or an annular sector about the vertical axis (the
// Couette cell, a full ring or a wedge), between two heights.
#include "engine/particle_store.hpp"
#include "engine/random.hpp"
#include "engine/vec3.hpp"

namespace sfrdem::scenarios {

struct FillRegion {
  enum class Shape { box, annulus };
  Shape shape = Shape::box;
  // Box: x and y ranges. Annulus: radii about the z axis and the angular extent 0 <= theta < angle.
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;
  double r_lo = 0, r_hi = 1, angle = 2.0 * M_PI;
  double z_lo = 0, z_hi = 1;
  bool periodic_y = false;  // box: y wraps (points need no margin from the y faces)

  double base_area() const;
  // This region cut down to the footprint the particles occupy (their spheres' extent in x and y,
  // or in radius; a periodic y and a wedge's angle are kept), so that a packing read from a file
  // into a larger container is measured over the floor it covers, not the container's.
  FillRegion occupied_by(const ParticleStore& particles) const;
  // A uniform random point whose sphere of radius `margin` stays inside the region (walls and wedge
  // faces are kept at arm's length; a periodic y wraps instead).
  Vec3 random_point(Random& random, double margin) const;
  bool contains(const Vec3& x) const;
};

}  // namespace sfrdem::scenarios
