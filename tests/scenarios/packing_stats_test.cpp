// A packing's bulk fraction is measured over the floor it covers: a simple cubic lattice (fraction
// pi/6 exactly, slab by slab) read into a container four times its footprint still measures pi/6,
// where the container's floor would give pi/24.
#include "scenarios/packing/packing_stats.hpp"
#include "scenarios/packing/region.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sfrdem::scenarios {
namespace {

ParticleStore cubic_lattice(int nx, int ny, int nz) {
  ParticleStore p;
  std::uint64_t id = 1;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) {
        ParticleState s;
        s.id = id++;
        s.x = Vec3(i + 0.5, j + 0.5, k + 0.5);
        p.add(s);
      }
  return p;
}

TEST(PackingStats, ABedInALargerBoxIsMeasuredOverItsOwnFootprint) {
  const ParticleStore lattice = cubic_lattice(10, 10, 10);
  FillRegion container;
  container.x_lo = -20;
  container.x_hi = 20;  // 40 x 10: four times the lattice's 10 x 10
  container.y_lo = 0;
  container.y_hi = 10;
  const FillRegion occupied = container.occupied_by(lattice);
  EXPECT_DOUBLE_EQ(occupied.base_area(), 100.0);
  const PackingStats stats = packing_stats(lattice, occupied.base_area());
  EXPECT_NEAR(stats.bulk_fraction, M_PI / 6.0, 1e-12);
  EXPECT_NEAR(stats.bed_height, 10.0, 1e-12);
  EXPECT_NEAR(packing_stats(lattice, container.base_area()).bulk_fraction, M_PI / 24.0, 1e-12);
  // A periodic y keeps its period whatever the particles' extent; the region never grows.
  container.periodic_y = true;
  container.y_hi = 12;
  EXPECT_DOUBLE_EQ(container.occupied_by(lattice).base_area(), 10.0 * 12.0);
  FillRegion small = container;
  small.x_lo = 2;
  small.x_hi = 5;
  EXPECT_DOUBLE_EQ(small.occupied_by(lattice).base_area(), 3.0 * 12.0);
}

TEST(PackingStats, AnAnnulusIsCutToTheRadiiItsParticlesReach) {
  // A ring of spheres at radii 18 and 32 (the couette-small packing's band) in a container from
  // r = 10 to 64: the footprint is the annulus 17.5 .. 32.5 over the same angle.
  ParticleStore p;
  for (int k = 0; k < 12; ++k) {
    const double theta = 0.02 * k;
    ParticleState s;
    s.id = k + 1;
    s.x = (k % 2 ? 32.0 : 18.0) * Vec3(std::cos(theta), std::sin(theta), 0.0) + Vec3(0, 0, 0.5);
    p.add(s);
  }
  FillRegion wedge;
  wedge.shape = FillRegion::Shape::annulus;
  wedge.r_lo = 10;
  wedge.r_hi = 64;
  wedge.angle = M_PI / 6.0;
  const FillRegion occupied = wedge.occupied_by(p);
  EXPECT_NEAR(occupied.r_lo, 17.5, 1e-12);
  EXPECT_NEAR(occupied.r_hi, 32.5, 1e-12);
  EXPECT_DOUBLE_EQ(occupied.angle, wedge.angle);
  EXPECT_NEAR(occupied.base_area(), 0.5 * wedge.angle * (32.5 * 32.5 - 17.5 * 17.5), 1e-9);
}

}  // namespace
}  // namespace sfrdem::scenarios
