// The displacement method over the geometries beyond the chapter's two: a rotation about a horizontal
// axis (a drum) and a slab along other axes, on synthetic frames whose motion is known exactly, and
// the mappings that cannot hold refused by name.
#include "measure/displacement_profiles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace sfrdem {
namespace {

PositionFrame frame_at(std::uint64_t step, double time, const PeriodicImages& images) {
  PositionFrame f;
  f.step = step;
  f.time = time;
  f.images = images;
  return f;
}

// A drum turning rigidly at omega about the y axis through (x, z) = (5, 7), periodic along y, its
// particles on rings of radius 2.25 .. 9.75 and drifting along the axis so that some cross y = 10.
// For a right-handed turn about +y, z turns towards x: the angle is atan2(x - 5, z - 7).
TEST(DisplacementMapping, ADrumTurningAboutAHorizontalAxisGivesItsAngularVelocityAtEveryRadius) {
  constexpr double omega = 0.05, dt = 2.0, drift = 0.75;
  PeriodicImages images;
  images.periodic = {false, true, false};
  images.lo = Vec3(-10.0, 0.0, -10.0);
  images.hi = Vec3(20.0, 10.0, 20.0);
  const TimeBlocks window{0.0, 20.0, 5};
  const std::vector<Slice> slices{{0.0, 5.0}, {5.0, 10.0}};
  DisplacementProfile profile(window, BinAxis::covering(2.0, 10.0, 0.5, "drum"), slices, RotationMapping{1, 7.0, 5.0},
                              "drum profile");
  for (int k = 0; k <= 10; ++k) {
    const double t = dt * k;
    PositionFrame f = frame_at(k, t, images);
    std::uint64_t id = 0;
    for (int ring = 0; ring < 16; ++ring) {
      const double r = 2.25 + 0.5 * ring;
      for (int n = 0; n < 12; ++n) {
        const double theta = 2.0 * std::numbers::pi * n / 12.0 + omega * t;
        const double y = std::fmod(0.8 * n + drift * t, 10.0);  // wrapped into [0, 10)
        f.id.push_back(id++);
        f.x.push_back(Vec3(5.0 + r * std::sin(theta), y, 7.0 + r * std::cos(theta)));
      }
    }
    profile.add_frame(std::move(f));
  }
  EXPECT_EQ(profile.statistics().pairs_used, 10u);
  const BlockedBins& bins = profile.bins();
  std::uint64_t samples = 0;
  for (int slice = 0; slice < 2; ++slice)
    for (int bin = 0; bin < bins.axis().count; ++bin) {
      const BinTotals t = bins.pooled(slice, bin);
      samples += t.count;
      if (t.count == 0) continue;
      // A rigid turn: every sample is omega, up to the rounding of the positions (|x| < 20 d, ulps of
      // 4e-15 d, over r >= 2 d and dt = 2 tau: 1e-15 per tau) and of two atan2 (measured: 3e-17).
      EXPECT_NEAR(t.mean(), omega, 1e-15) << "slice " << slice << ", r = " << bins.axis().centre(bin);
      // ... so every sample alike: the spread of values 1e-15 apart (measured: 1e-18, rounding).
      EXPECT_NEAR(t.sum_squares / t.count - t.mean() * t.mean(), 0.0, 1e-17);
    }
  // Every particle of every pair, each in the one slice its midpoint along y lies in: the midpoint
  // of the displacement unwrapped across y = 10, not of the two stored positions.
  EXPECT_EQ(samples, 10u * 16u * 12u);
  std::uint64_t lower = 0;
  for (int k = 0; k < 10; ++k)
    for (int n = 0; n < 12; ++n) lower += std::fmod(0.8 * n + drift * dt * (k + 0.5), 10.0) < 5.0 ? 16 : 0;
  std::uint64_t in_lower = 0;
  for (int bin = 0; bin < bins.axis().count; ++bin) in_lower += bins.pooled(0, bin).count;
  EXPECT_EQ(in_lower, lower);
  // Rings land in their own bins (r = 2.25 in [2, 2.5), ...): the bin coordinate is the radius.
  EXPECT_EQ(bins.pooled(0, 0).count + bins.pooled(1, 0).count, 10u * 12u);
}

// Bins across y, slices along x (one, holding the whole box: slices are open intervals), the value
// +u_x: a uniform flow along x through a periodic x.
TEST(DisplacementMapping, ASlabAlongOtherAxesGivesTheVelocityComponentItNames) {
  constexpr double u = 0.4, dt = 0.5;
  PeriodicImages images;
  images.periodic = {true, false, false};
  images.lo = Vec3(0.0, 0.0, 0.0);
  images.hi = Vec3(4.0, 8.0, 3.0);
  DisplacementProfile profile(TimeBlocks{0.0, 5.0, 2}, BinAxis::covering(0.0, 8.0, 1.0, "slab"),
                              std::vector<Slice>{{-1.0, 5.0}}, SlabMapping{1, 0, 0, 1.0}, "slab profile");
  for (int k = 0; k <= 10; ++k) {
    PositionFrame f = frame_at(k, dt * k, images);
    for (int n = 0; n < 32; ++n) {
      f.id.push_back(n);
      f.x.push_back(Vec3(std::fmod(0.125 * n + u * dt * k, 4.0), 0.25 * n, 1.5));
    }
    profile.add_frame(std::move(f));
  }
  for (int bin = 0; bin < 8; ++bin) {
    const BinTotals t = profile.bins().pooled(0, bin);
    EXPECT_EQ(t.count, 10u * 4u) << "y bin " << bin;
    // The rounding of positions below 4 d (ulps of 9e-16) over dt = 0.5 tau (measured: 1.7e-16).
    EXPECT_NEAR(t.mean(), u, 2e-15) << "y bin " << bin;
  }
}

TEST(DisplacementMapping, MappingsThatCannotHoldAreRefusedByName) {
  const TimeBlocks window{0.0, 1.0, 1};
  const BinAxis axis = BinAxis::covering(0.0, 1.0, 0.5, "t");
  const std::vector<Slice> slices{{0.0, 1.0}};
  const auto refused = [&](const DisplacementMapping& m) {
    try {
      DisplacementProfile(window, axis, slices, m, "my profile");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refused(SlabMapping{2, 2, 2, -1.0}).find("my profile: a slab's bins and slices"), std::string::npos);
  EXPECT_NE(refused(SlabMapping{0, 3, 2, -1.0}).find("my profile: a slab's axes"), std::string::npos);
  EXPECT_NE(refused(SlabMapping{0, 2, 2, 0.0}).find("sign"), std::string::npos);
  EXPECT_NE(refused(RotationMapping{-1, 0.0, 0.0}).find("my profile: a rotation axis"), std::string::npos);
  EXPECT_EQ(refused(RotationMapping{0, 0.0, 0.0}), "");

  // Across the rotation axis a periodic box has no minimum image for an angle: refused, not guessed.
  PeriodicImages across;
  across.periodic = {false, false, true};
  across.hi = Vec3(1.0, 1.0, 1.0);
  DisplacementProfile about_y(window, axis, slices, RotationMapping{1, 0.0, 0.0}, "drum profile");
  try {
    about_y.add_pair(frame_at(0, 0.0, across), frame_at(1, 1.0, across));
    ADD_FAILURE() << "frames periodic across the rotation axis were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("drum profile: the frames are periodic along z, across the rotation axis"),
              std::string::npos)
        << e.what();
  }

  // The engine's wedge turns about the vertical: frames with one cannot be unwrapped about x.
  PeriodicImages wedge;
  wedge.wedge_angle = std::numbers::pi / 6.0;
  DisplacementProfile about_x(window, axis, slices, RotationMapping{0, 0.0, 0.0}, "drum profile");
  PositionFrame a = frame_at(0, 0.0, wedge), b = frame_at(1, 1.0, wedge);
  try {
    about_x.add_pair(a, b);
    ADD_FAILURE() << "a wedge about another axis was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("drum profile: the frames' wedge turns about the vertical"), std::string::npos);
  }
  EXPECT_EQ(about_x.statistics().pairs_offered, 0u);
}

}  // namespace
}  // namespace sfrdem
