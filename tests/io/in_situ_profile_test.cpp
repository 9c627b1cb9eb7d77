// The two routes to a velocity profile, frames captured from the live simulation ("in situ") and
// frames written as snapshot files and read back, give identical numbers on a real simulation.
#include "measure/displacement_profiles.hpp"
#include "measure/flow_rate_profile.hpp"
#include "engine/random.hpp"
#include "io/snapshot_file.hpp"

#include "../engine/test_support.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <filesystem>
#include <unistd.h>

namespace sfrdem::io {
namespace {

namespace fs = std::filesystem;

// A loose layer falling onto a floor in a box periodic in x and y, with random horizontal velocities
// so that particles cross the periodic faces; particles leaving x < 1 are deleted half-way, as at an
// orifice, so that later frames lack them.
Simulation falling_layer() {
  auto settings = testing::hooke_settings();
  settings.gravity = Vec3(0.0, 0.0, -1.0);
  Simulation s(settings);
  Random random(11);
  std::uint64_t id = 1;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 8; ++i) {
        const Vec3 x(0.75 + 1.5 * i, 0.75 + 1.5 * j, 0.6 + 1.1 * k);
        s.particles().add(testing::sphere(id++, x, Vec3(random.uniform(-5, 5), random.uniform(-5, 5), random.uniform(-1, 0))));
      }
  s.boundaries().set_periodic_box(Vec3::Zero(), Vec3(12.0, 6.0, 20.0), {true, true, false});
  s.add_wall(testing::plane_wall(Vec3::Zero(), Vec3::UnitZ(), settings.pair, "floor"));
  s.initialise();
  return s;
}

template <class T>
void expect_same_bins(const T& a, const T& b) {
  const BlockedBins& x = a.bins();
  const BlockedBins& y = b.bins();
  std::uint64_t samples = 0;
  for (int block = 0; block < x.window().count; ++block) {
    EXPECT_EQ(x.pairs(block), y.pairs(block));
    for (std::size_t s = 0; s < x.slices().size(); ++s)
      for (int bin = 0; bin < x.axis().count; ++bin) {
        const auto& p = x.totals(block, static_cast<int>(s), bin);
        const auto& q = y.totals(block, static_cast<int>(s), bin);
        EXPECT_EQ(p.count, q.count);
        EXPECT_EQ(std::bit_cast<std::uint64_t>(p.sum), std::bit_cast<std::uint64_t>(q.sum));
        EXPECT_EQ(std::bit_cast<std::uint64_t>(p.sum_squares), std::bit_cast<std::uint64_t>(q.sum_squares));
        samples += p.count;
      }
  }
  EXPECT_GT(samples, 500u);  // the comparison is not vacuous
}

// A rotation's profile refuses frames periodic across its axis (measure/displacement_mapping.hpp):
// the Couette profiles compare the two routes on the same frames with x and y closed, which moves
// no particle (the angles of those that cross are then wrong alike on both routes).
PositionFrame closed_across_the_axis(PositionFrame f) {
  f.images.periodic[0] = f.images.periodic[1] = false;
  return f;
}

TEST(InSituProfiles, SameNumbersAsFromSnapshotFiles) {
  const fs::path folder = fs::temp_directory_path() / ("sfrdem-in-situ-" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);

  SiloProfileSettings silo;
  silo.window = {0.0, 0.2, 4};
  silo.heights = {0.6, 1.7, 2.8};
  silo.x_lo = 0.0;
  silo.x_hi = 12.0;
  silo.bin_width = 1.5;
  CouetteProfileSettings couette;
  couette.window = silo.window;
  couette.axis_x = 6.0;
  couette.axis_y = 3.0;
  couette.r_lo = 0.0;
  couette.r_hi = 6.0;
  couette.measurement_slice = {0.0, 4.0};
  couette.height_slice_starts = {0.0, 1.0, 2.0};
  couette.inner_radius = 1.0;
  couette.wall_angular_velocity = 1.0;

  SiloVelocityProfiles silo_live(silo), silo_files(silo);
  CouetteVelocityProfiles couette_live(couette), couette_files(couette);
  FlowRateSeries removals;
  Simulation s = falling_layer();
  std::vector<std::string> snapshots;
  int crossings = 0;
  for (int frame = 0; frame <= 10; ++frame) {
    const std::vector<Vec3> before = s.particles().x;
    const std::vector<std::uint64_t> ids = s.particles().id;
    if (frame > 0) s.run(200);  // 0.02 tau between frames
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const std::size_t slot = testing::slot_of_id(s, ids[k]);
      if (slot < s.particles().size() && std::abs(s.particles().x[slot].x() - before[k].x()) > 6.0) ++crossings;
    }
    if (frame == 5) s.remove_where([&](std::size_t k) { return s.particles().x[k].x() < 1.0; });
    silo_live.add_frame(capture_positions(s));
    couette_live.add_frame(closed_across_the_axis(capture_positions(s)));
    removals.record(s);
    snapshots.push_back((folder / ("frame" + std::to_string(frame) + ".snap")).string());
    write_snapshot(snapshots.back(), snapshot_of(s, frame % 2 == 0));
  }
  for (const auto& path : snapshots) {
    const SnapshotFrame f = read_snapshot(path);
    silo_files.add_frame(f.positions);
    couette_files.add_frame(closed_across_the_axis(f.positions));
  }
  fs::remove_all(folder);

  EXPECT_GT(crossings, 0);  // some pairs need the periodic unwrapping
  expect_same_bins(silo_live, silo_files);
  expect_same_bins(couette_live, couette_files);
  EXPECT_EQ(silo_live.statistics().pairs_used, 10u);
  // The removal takes effect at the next step: frame 6 onwards lacks those particles.
  ASSERT_GT(s.removed_count(), 0u);
  EXPECT_EQ(silo_live.statistics().particles_dropped, s.removed_count());
  EXPECT_EQ(silo_files.statistics().particles_dropped, s.removed_count());
  EXPECT_EQ(removals.rate(0.0, 0.2).removed, s.removed_count());
  const auto a = couette_live.linear_profile(), b = couette_files.linear_profile();
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.value[k]), std::bit_cast<std::uint64_t>(b.value[k]));
    if (!std::isnan(a.uncertainty[k])) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a.uncertainty[k]), std::bit_cast<std::uint64_t>(b.uncertainty[k]));
    }
  }
}

}  // namespace
}  // namespace sfrdem::io
