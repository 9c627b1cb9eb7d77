// The displacement method of docs/physics/dem.md §4.4 and §5.4 on synthetic frames whose velocity field is
// known exactly: the profiles must reproduce it to rounding, whatever boundaries the particles cross.
#include "measure/displacement_profiles.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

namespace sfrdem {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kEps = std::numeric_limits<double>::epsilon();

PositionFrame empty_frame(std::uint64_t step, double time, const PeriodicImages& images = {}) {
  PositionFrame f;
  f.step = step;
  f.time = time;
  f.images = images;
  return f;
}

void add(PositionFrame& f, std::uint64_t id, const Vec3& x) {
  f.id.push_back(id);
  f.x.push_back(x);
}

// ---------------------------------------------------------------------------------------------
// Silo

// The SFR's point-orifice profile v = exp(-x^2 / (4 b z)) / sqrt(4 pi b z) (docs/physics/sfr.md §4), scaled so that
// particles stay inside their slice over one pair (|dz| = 2 v < 1).
double gaussian_flow(double x, double z) {
  constexpr double b = 2.0;
  return 2.0 * std::exp(-x * x / (4.0 * b * z)) / std::sqrt(4.0 * kPi * b * z);
}

TEST(SiloVelocityProfile, GaussianFlowIsRecoveredExactlyWithCountsPerBin) {
  SiloProfileSettings settings;  // thesis defaults: window 120..200 in 10 blocks, heights 10 and 30, |x| < 75
  SiloVelocityProfiles profiles(settings);
  const double dt = 2.0;
  const auto particles_in_bin = [](int bin) { return 1 + bin % 3; };
  std::uint64_t step = 0;
  for (double t = 120.0; t < 200.0; t += dt) {
    PositionFrame a = empty_frame(step, t), b = empty_frame(step + 1, t + dt);
    step += 2;
    std::uint64_t id = 1;
    for (double z0 : settings.heights)
      for (int bin = 0; bin < 150; ++bin) {
        const double x = -74.5 + bin;
        for (int k = 0; k < particles_in_bin(bin); ++k, ++id) {
          // Start 0.2 d above the slice centre and fall by 2 v: the midpoint stays in the slice.
          const Vec3 start(x, 0.5 + k, z0 + 0.2);
          add(a, id, start);
          add(b, id, start - Vec3(0.0, 0.0, gaussian_flow(x, z0) * dt));
        }
      }
    profiles.add_pair(a, b);
  }
  ASSERT_EQ(profiles.statistics().pairs_used, 40u);
  for (std::size_t h = 0; h < settings.heights.size(); ++h) {
    const double z0 = settings.heights[h];
    const sfr::Profile p = profiles.velocity_profile(h);
    const sfr::Profile flux = profiles.flux_profile(h);
    ASSERT_EQ(p.size(), 150u);
    EXPECT_EQ(p.coordinate, "x");
    EXPECT_EQ(p.quantity, "v_down");
    double weight = 0.0, second = 0.0;
    for (int bin = 0; bin < 150; ++bin) {
      const double x = -74.5 + bin;
      const double v = gaussian_flow(x, z0);
      EXPECT_EQ(p.position[bin], x);
      // u_z comes from a difference of heights near z0 + 0.2: its rounding is a few ulp of z over dt.
      const double rounding = 4.0 * kEps * (z0 + 1.0) / dt;
      EXPECT_NEAR(p.value[bin], v, rounding) << "bin " << bin << " at z = " << z0;
      EXPECT_EQ(p.samples[bin], 40.0 * particles_in_bin(bin));
      // Every block holds the same samples, so the block spread is rounding only.
      EXPECT_LE(p.uncertainty[bin], rounding);
      EXPECT_NEAR(flux.value[bin], particles_in_bin(bin) * v, particles_in_bin(bin) * rounding);
      weight += p.value[bin];
      second += x * x * p.value[bin];
    }
    // sigma^2 = sum x^2 v / sum v over the bins. For a Gaussian sampled at bin centres the sums equal
    // the integrals up to exp(-2 pi^2 sigma^2) (Poisson summation) and the tails beyond |x| = 75
    // (6.8 sigma at z = 30, below 1e-9 relative): sigma^2 = 2 b z, the SFR's slope L_s = 2b = 4 d.
    EXPECT_NEAR(second / weight, 4.0 * z0, 1e-8 * 4.0 * z0);
    for (int b = 0; b < profiles.blocks(); ++b) {
      const sfr::Profile block = profiles.velocity_profile(h, {b, b + 1});
      EXPECT_TRUE(block.uncertainty.empty());
      for (int bin = 0; bin < 150; ++bin) {
        EXPECT_EQ(block.samples[bin], 4.0 * particles_in_bin(bin));
        EXPECT_NEAR(block.value[bin], gaussian_flow(-74.5 + bin, z0), 4.0 * kEps * (z0 + 1.0) / dt);
      }
    }
  }
}

TEST(SiloVelocityProfile, PlugFlowCountsOnlyTheSamplesWhoseMidpointIsInTheSlice) {
  SiloProfileSettings settings;
  settings.window = {0.0, 10.0, 5};
  settings.heights = {5.0};
  settings.x_lo = -10.0;
  settings.x_hi = 10.0;
  SiloVelocityProfiles profiles(settings);
  // A plug falls at 0.25 d/tau over |x| < 3 from z = 5.4375, one particle per bin; the rest of the
  // layer sits still at z = 5. Frames every tau (all heights exact in binary).
  for (int frame = 0; frame <= 10; ++frame) {
    PositionFrame f = empty_frame(frame, frame);
    for (int bin = 0; bin < 20; ++bin) {
      const double x = -9.5 + bin;
      add(f, bin + 1, Vec3(x, 0.5, std::abs(x) < 3.0 ? 5.4375 - 0.25 * frame : 5.0));
    }
    profiles.add_frame(std::move(f));
  }
  // Plug midpoints 5.3125, 5.0625, 4.8125, 4.5625 lie in 4.5 < z < 5.5; from 4.3125 on they do not.
  const sfr::Profile p = profiles.velocity_profile(0);
  for (int bin = 0; bin < 20; ++bin) {
    const bool plug = std::abs(p.position[bin]) < 3.0;
    EXPECT_EQ(p.samples[bin], plug ? 4.0 : 10.0) << bin;
    EXPECT_EQ(p.value[bin], plug ? 0.25 : 0.0) << bin;
  }
  // The four plug samples fall in blocks 0 and 1 (pairs 0-1 and 2-3): two blocks, no spread.
  EXPECT_EQ(p.uncertainty[10], 0.0);
  EXPECT_EQ(profiles.velocity_profile(0, {2, 3}).samples[10], 0.0);
}

TEST(SiloVelocityProfile, PeriodicCrossingIsUnwrappedAndMissingParticlesAreDropped) {
  PeriodicImages images;
  images.periodic = {true, true, false};
  images.lo = Vec3(-75.0, 0.0, 0.0);
  images.hi = Vec3(75.0, 8.0, 100.0);
  SiloProfileSettings settings;
  settings.window = {0.0, 2.0, 1};
  SiloVelocityProfiles profiles(settings);
  PositionFrame a = empty_frame(0, 0.0, images), b = empty_frame(1, 2.0, images);
  // 1: crosses x = 75 and is seen at -74.9; its midpoint x = 75 wraps to -75, bin 0 (not x = 0).
  add(a, 1, Vec3(74.9, 4.0, 10.2));
  add(b, 1, Vec3(-74.9, 4.0, 9.8));
  // 2: crosses y = 8 (seen at y = 0.1): its z displacement is unaffected.
  add(a, 2, Vec3(20.5, 7.9, 10.4));
  add(b, 2, Vec3(20.5, 0.1, 9.6));
  // 3 leaves through the orifice (only in a); 4 is inserted (only in b).
  add(a, 3, Vec3(-0.5, 4.0, 10.0));
  add(b, 4, Vec3(-0.5, 4.0, 10.0));
  profiles.add_pair(a, b);
  const sfr::Profile p = profiles.velocity_profile(0);
  EXPECT_EQ(p.samples[0], 1.0);
  EXPECT_NEAR(p.value[0], 0.2, 1e-14);
  EXPECT_EQ(p.samples[95], 1.0);  // x = 20.5
  EXPECT_NEAR(p.value[95], 0.4, 1e-14);
  EXPECT_EQ(p.samples[74], 0.0);  // x = -0.5: neither 3 nor 4 is sampled
  EXPECT_EQ(p.samples[75], 0.0);  // a naive midpoint of particle 1 would land here
  double total = 0.0;
  for (double s : p.samples) total += s;
  EXPECT_EQ(total, 2.0);
  EXPECT_EQ(profiles.statistics().particles_matched, 2u);
  EXPECT_EQ(profiles.statistics().particles_dropped, 2u);
}

// ---------------------------------------------------------------------------------------------
// Couette

double angular_velocity(double r) { return 0.01 * std::exp(-(r - 40.0) / 4.0); }

// Rings at the bin centres 40.25, 40.75, ... 59.75 rotate rigidly at omega(r); eight particles per
// ring in the measurement slice (z = 5.5) and four low ones (z = 1.5). place(theta, theta one frame
// earlier, frame) maps the exact polar angle to the one the engine would store.
template <class Place>
CouetteVelocityProfiles rotate_rings(const CouetteProfileSettings& settings, const PeriodicImages& images,
                                     double arc, Place place) {
  CouetteVelocityProfiles profiles(settings);
  int frame = 0;
  for (double t = 500.0; t <= 1100.0 + 1e-9; t += 2.0, ++frame) {
    PositionFrame f = empty_frame(frame, t, images);
    std::uint64_t id = 1;
    for (int ring = 0; ring < 40; ++ring) {
      const double r = 40.25 + 0.5 * ring;
      for (int j = 0; j < 12; ++j, ++id) {
        const double start = arc * (j + 0.5) / 12.0 + 0.1 * ring;
        const double theta = place(start + angular_velocity(r) * (t - 500.0), start + angular_velocity(r) * (t - 502.0), frame);
        add(f, id, Vec3(r * std::cos(theta), r * std::sin(theta), j < 8 ? 5.5 : 1.5));
      }
    }
    profiles.add_frame(std::move(f));
  }
  return profiles;
}

void expect_rigid_rotation(const CouetteVelocityProfiles& profiles) {
  ASSERT_EQ(profiles.statistics().pairs_used, 300u);
  const sfr::Profile omega = profiles.angular_profile();
  const sfr::Profile v = profiles.linear_profile();
  ASSERT_EQ(omega.size(), 40u);
  EXPECT_EQ(omega.quantity, "omega/omega_w");
  EXPECT_EQ(v.quantity, "v_theta/v_w");
  for (int ring = 0; ring < 40; ++ring) {
    const double r = 40.25 + 0.5 * ring;
    EXPECT_EQ(omega.position[ring], r);
    EXPECT_EQ(omega.samples[ring], 8.0 * 300);
    // Polar angles carry a few ulp of pi (and of r / r) of rounding: |error in dtheta| < 1e-14,
    // over dt = 2 and omega_w = 0.01 that is 5e-13 in omega / omega_w.
    EXPECT_NEAR(omega.value[ring], angular_velocity(r) / 0.01, 5e-13) << "r = " << r;
    EXPECT_NEAR(v.value[ring], angular_velocity(r) * r / (0.01 * 40.0), 5e-13 * r / 40.0) << "r = " << r;
    EXPECT_LT(omega.uncertainty[ring], 5e-13);
  }
  // Height study: slice 1 is 1 < z < 2 (the low particles), slice 3 is 5 < z < 6, slice 2 (3..4) is empty.
  ASSERT_EQ(profiles.slice_count(), 6u);
  EXPECT_EQ(profiles.slice(1).lo, 1.0);
  EXPECT_EQ(profiles.slice(1).hi, 2.0);
  const sfr::Profile low = profiles.angular_profile(1);
  const sfr::Profile middle = profiles.angular_profile(3);
  const sfr::Profile empty = profiles.angular_profile(2);
  for (int ring = 0; ring < 40; ++ring) {
    EXPECT_EQ(low.samples[ring], 4.0 * 300);
    EXPECT_EQ(middle.samples[ring], 8.0 * 300);
    EXPECT_EQ(empty.samples[ring], 0.0);
    EXPECT_EQ(empty.value[ring], 0.0);
    EXPECT_TRUE(std::isnan(empty.uncertainty[ring]));
    EXPECT_NEAR(low.value[ring], angular_velocity(40.25 + 0.5 * ring) / 0.01, 5e-13);
  }
  ASSERT_EQ(profiles.blocks(), 10);
  for (int b = 0; b < 10; ++b) {
    EXPECT_EQ(profiles.bins().pairs(b), 30u);
    EXPECT_EQ(profiles.linear_profile(0, {b, b + 1}).samples[0], 8.0 * 30);
  }
}

TEST(CouetteVelocityProfile, RigidRotationOfTheFullAnnulusAcrossThetaPi) {
  // Whole annulus; atan2 jumps at theta = +-pi, which the inner rings cross several times.
  const auto profiles = rotate_rings(CouetteProfileSettings{}, PeriodicImages{}, 2.0 * kPi,
                                     [](double theta, double, int) { return theta; });
  expect_rigid_rotation(profiles);
}

TEST(CouetteVelocityProfile, RigidRotationInAThirtyDegreeWedgeAcrossItsFaces) {
  PeriodicImages wedge;
  wedge.wedge_angle = kPi / 6.0;
  // The engine remaps a particle into [0, Theta) only at neighbour rebuilds. Here even frames follow a
  // rebuild; odd frames keep the previous frame's remap, so a particle that has crossed the face
  // since is seen just beyond it (theta > Theta).
  const double angle = wedge.wedge_angle;
  const auto profiles = rotate_rings(CouetteProfileSettings{}, wedge, angle, [&](double theta, double before, int frame) {
    const double turns = std::floor((frame % 2 ? before : theta) / angle);
    return theta - angle * turns;
  });
  expect_rigid_rotation(profiles);
}

TEST(CouetteVelocityProfile, RigidRotationInAWedgeThatDoesNotDivideTheCircle) {
  PeriodicImages wedge;
  wedge.wedge_angle = 1.9;  // 109 degrees: atan2's jump at +-pi is not a multiple of the wedge angle
  const auto profiles = rotate_rings(CouetteProfileSettings{}, wedge, wedge.wedge_angle, [&](double theta, double, int) {
    return theta - wedge.wedge_angle * std::floor(theta / wedge.wedge_angle);
  });
  expect_rigid_rotation(profiles);
}

TEST(CouetteVelocityProfile, OffCentreWedgeIsRejected) {
  PeriodicImages wedge;
  wedge.wedge_angle = kPi / 6.0;
  wedge.wedge_centre = Vec3(1.0, 0.0, 0.0);
  CouetteVelocityProfiles profiles(CouetteProfileSettings{});
  PositionFrame a = empty_frame(0, 500.0, wedge), b = empty_frame(1, 502.0, wedge);
  EXPECT_THROW(profiles.add_pair(a, b), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Images, windows, pairs

TEST(PeriodicImages, NearestImageUnwrapsBoxAndWedge) {
  PeriodicImages box;
  box.periodic = {false, true, true};
  box.lo = Vec3(0.0, 0.0, -5.0);
  box.hi = Vec3(10.0, 8.0, 5.0);
  EXPECT_TRUE(box.nearest_image(Vec3(9.9, 7.9, 4.9), Vec3(0.1, 0.1, -4.9)).isApprox(Vec3(0.1, 8.1, 5.1)));
  EXPECT_TRUE(box.wrapped(Vec3(-1.0, 8.5, 5.0)).isApprox(Vec3(-1.0, 0.5, -5.0)));

  PeriodicImages wedge;
  wedge.wedge_angle = kPi / 6.0;
  const double r = 50.0;
  const Vec3 before(r * std::cos(0.52), r * std::sin(0.52), 3.0);
  const Vec3 remapped(r * std::cos(0.53 - kPi / 6.0), r * std::sin(0.53 - kPi / 6.0), 3.0);
  EXPECT_TRUE(wedge.nearest_image(before, remapped).isApprox(Vec3(r * std::cos(0.53), r * std::sin(0.53), 3.0), 1e-14));
  EXPECT_NEAR(angular_displacement(0.01 - kPi / 6.0, kPi / 6.0).dtheta, 0.01, 1e-15);
  EXPECT_EQ(angular_displacement(0.01 - kPi / 6.0, kPi / 6.0).turns, -1);
  EXPECT_NEAR(angular_displacement(-2.0 * kPi + 0.02, 0.0).dtheta, 0.02, 1e-15);
  EXPECT_NEAR(angular_displacement(2.0 * kPi - 0.02, 0.0).dtheta, -0.02, 1e-15);
  EXPECT_EQ(angular_displacement(kPi, 0.0).dtheta, kPi);  // the interval (-pi, pi] is closed above
}

TEST(DisplacementProfiles, OnlyPairsWithBothFramesInTheWindowCountAndBlocksSplitTheWindow) {
  SiloProfileSettings settings;  // 120 <= t <= 200, 10 blocks of 8 tau
  settings.heights = {10.0};
  SiloVelocityProfiles profiles(settings);
  // Frame times as a run produces them: step x dt in floating point (2000000 x 1e-4 is not 200).
  const double dt = 1e-4;
  for (std::uint64_t step = 1180000; step <= 2020000; step += 20000) {
    PositionFrame f = empty_frame(step, static_cast<double>(step) * dt);
    add(f, 1, Vec3(0.5, 0.5, 10.0 - 1e-3 * f.time));
    profiles.add_frame(std::move(f));
  }
  // 42 pairs offered from 118 to 202; (118, 120) and (200, 202) have a frame outside.
  EXPECT_EQ(profiles.statistics().pairs_offered, 42u);
  EXPECT_EQ(profiles.statistics().pairs_used, 40u);
  for (int b = 0; b < 10; ++b) EXPECT_EQ(profiles.bins().pairs(b), 4u) << "block " << b;
  EXPECT_EQ(profiles.velocity_profile(0).samples[75], 40.0);

  // A frame clearly past the end (by 1e-3 tau, far more than the rounding tolerance) is outside.
  SiloVelocityProfiles late(settings);
  PositionFrame a = empty_frame(0, 199.0), b = empty_frame(1, 200.001);
  late.add_pair(a, b);
  EXPECT_EQ(late.statistics().pairs_used, 0u);
}

TEST(DisplacementProfiles, InconsistentPairsAreRejected) {
  SiloVelocityProfiles profiles(SiloProfileSettings{});
  PositionFrame a = empty_frame(0, 130.0), b = empty_frame(1, 132.0);
  add(a, 7, Vec3::Zero());
  add(a, 7, Vec3::Zero());
  EXPECT_THROW(profiles.add_pair(a, b), std::invalid_argument);  // id 7 twice
  EXPECT_EQ(profiles.statistics().pairs_offered, 0u);           // a rejected pair leaves no trace
  PositionFrame c = empty_frame(2, 130.0);
  EXPECT_THROW(profiles.add_pair(b, c), std::invalid_argument);  // earlier second frame
  PositionFrame d = empty_frame(3, 134.0);
  d.images.periodic[1] = true;
  EXPECT_THROW(profiles.add_pair(b, d), std::invalid_argument);  // other boundaries
  SiloProfileSettings backwards;
  backwards.window = {200.0, 120.0, 10};
  EXPECT_THROW(SiloVelocityProfiles{backwards}, std::invalid_argument);
  SiloProfileSettings ragged;
  ragged.x_hi = 74.5;  // 149.5 bins of width 1
  EXPECT_THROW(SiloVelocityProfiles{ragged}, std::invalid_argument);
}

// The state saved half-way and loaded into a fresh accumulator continues exactly as an
// uninterrupted one, including the last frame waiting for its partner.
TEST(DisplacementProfiles, SavedStateResumesBitForBit) {
  const CouetteProfileSettings settings;
  auto frame = [](int k) {
    PositionFrame f = empty_frame(k, 500.0 + 2.0 * k);
    for (int j = 0; j < 200; ++j) {
      const double r = 40.1 + 0.1 * j, theta = 0.3 * j + 0.01 * std::exp(-(r - 40.0) / 5.0) * 2.0 * k + 1e-3 * std::sin(k * j);
      add(f, j + 1, Vec3(r * std::cos(theta), r * std::sin(theta), 3.5 + 0.02 * j));
    }
    return f;
  };
  CouetteVelocityProfiles whole(settings), first_half(settings), resumed(settings);
  for (int k = 0; k <= 300; ++k) whole.add_frame(frame(k));
  for (int k = 0; k <= 150; ++k) first_half.add_frame(frame(k));
  std::stringstream state;
  first_half.save(state);
  resumed.load(state);
  for (int k = 151; k <= 300; ++k) resumed.add_frame(frame(k));
  const auto& a = whole.bins();
  const auto& b = resumed.bins();
  for (int block = 0; block < 10; ++block) {
    EXPECT_EQ(a.pairs(block), b.pairs(block));
    for (std::size_t s = 0; s < a.slices().size(); ++s)
      for (int bin = 0; bin < a.axis().count; ++bin) {
        const auto& x = a.totals(block, static_cast<int>(s), bin);
        const auto& y = b.totals(block, static_cast<int>(s), bin);
        EXPECT_EQ(x.count, y.count);
        EXPECT_EQ(std::bit_cast<std::uint64_t>(x.sum), std::bit_cast<std::uint64_t>(y.sum));
        EXPECT_EQ(std::bit_cast<std::uint64_t>(x.sum_squares), std::bit_cast<std::uint64_t>(y.sum_squares));
      }
  }
  EXPECT_GT(a.pairs(), 0u);
  EXPECT_EQ(whole.statistics().particles_matched, resumed.statistics().particles_matched);

  CouetteProfileSettings other = settings;
  other.wall_angular_velocity = 0.05;
  CouetteVelocityProfiles mismatched(other);
  std::stringstream again;
  first_half.save(again);
  EXPECT_THROW(mismatched.load(again), std::runtime_error);
  CouetteVelocityProfiles cut(settings);
  std::stringstream full;
  first_half.save(full);
  std::stringstream half(full.str().substr(0, full.str().size() / 2));
  try {
    cut.load(half);
    FAIL() << "a truncated state loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  SiloVelocityProfiles silo(SiloProfileSettings{});
  std::stringstream couette_state;
  first_half.save(couette_state);
  EXPECT_THROW(silo.load(couette_state), std::runtime_error);  // wrong magic
}

}  // namespace
}  // namespace sfrdem
