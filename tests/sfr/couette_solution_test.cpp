// The Couette prediction: raw profile U(r), half-widths, wall hypotheses (docs/physics/sfr.md §5.5-5.8, §6.2).
// Reference values are matched to the digits docs/physics/sfr.md prints. The spot density is evaluated to ~1e-13
// (Chebyshev series at their rounding floor), so any mismatch is a modelling difference, not noise.
#include "expect_digits.hpp"

#include "sfr/couette_prediction.hpp"
#include "sfr/couette_spot_density.hpp"
#include "sfr/couette_wall_model.hpp"
#include "sfr/parameter_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

constexpr double degree = std::numbers::pi / 180.0;

double raw_half_width(double Ls, double phi_deg, double r_in, double r_out, sfr::FitQuantity quantity,
                      sfr::DriftRule rule = sfr::DriftRule::slip_projection) {
  sfr::CouetteParams p;
  p.Ls = Ls;
  p.phi_deg = phi_deg;
  p.r_in = r_in;
  p.r_out = r_out;
  p.drift.rule = rule;
  const sfr::CouettePrediction prediction = sfr::couette_prediction(p);
  return quantity == sfr::FitQuantity::linear ? prediction.raw_fit_linear.half_width
                                              : prediction.raw_fit_angular.half_width;
}

TEST(CouetteSolution, ReproducesTheReferenceVelocities) {
  const sfr::CouetteStress stress(25.0 * degree, 40.0);
  const sfr::CouetteSpotDensity four(stress, 60.0, {4.0, 1.0}, {});
  const sfr::CouetteSpotDensity three(stress, 60.0, {3.0, 1.0}, {});
  EXPECT_DOUBLE_EQ(four.velocity(40.0), 1.0);
  EXPECT_DIGITS(four.velocity(40.5), "7.7845e-1");
  EXPECT_DIGITS(four.velocity(41.0), "6.0617e-1");
  EXPECT_DIGITS(four.velocity(42.0), "3.6740e-1");
  EXPECT_DIGITS(four.velocity(45.0), "8.1288e-2");
  EXPECT_DIGITS(four.velocity(50.0), "6.4593e-3");
  EXPECT_DIGITS(four.velocity(55.0), "5.0573e-4");
  EXPECT_DIGITS(four.velocity(60.0), "3.9271e-5");
  EXPECT_DIGITS(three.velocity(45.0), "3.7633e-2");
  EXPECT_DIGITS(three.velocity(50.0), "1.3575e-3");
  EXPECT_DIGITS(three.velocity(55.0), "4.7688e-5");
  EXPECT_DIGITS(three.velocity(58.0), "6.3427e-6");
}

TEST(CouetteSolution, ZeroRadialFluxProfileObeysItsOde) {
  // J_r = 0: d ln(rho)/dr = (2/Ls) d_r; checked by differences of the Chebyshev representation.
  const sfr::CouetteStress stress(25.0 * degree, 40.0);
  const sfr::CouetteSpotDensity density(stress, 60.0, {4.0, 1.0}, {});
  for (double r : {40.5, 44.0, 51.0, 59.0}) {
    const double h = 1e-4;
    const double slope = (density.log_density(r + h) - density.log_density(r - h)) / (2.0 * h);
    EXPECT_NEAR(slope, 2.0 / 4.0 * density.drift_direction(r).x(), 1e-8);
  }
  EXPECT_DOUBLE_EQ(density.log_density(40.0), 0.0);
}

TEST(CouetteSolution, ReproducesTheReferenceHalfWidths) {
  using sfr::FitQuantity;
  const struct {
    double phi;
    const char* b;
  } ls3[] = {{20, "1.019"}, {22, "1.026"}, {24, "1.033"}, {25, "1.037"}, {26, "1.041"}, {28, "1.049"}, {30, "1.059"}};
  for (const auto& row : ls3) EXPECT_DIGITS(raw_half_width(3.0, row.phi, 40, 60, FitQuantity::linear), row.b) << row.phi;
  EXPECT_DIGITS(raw_half_width(3.0, 20, 40, 60, FitQuantity::angular), "0.991");
  EXPECT_DIGITS(raw_half_width(3.0, 25, 40, 60, FitQuantity::angular), "1.007");
  EXPECT_DIGITS(raw_half_width(3.0, 30, 40, 60, FitQuantity::angular), "1.028");
  EXPECT_DIGITS(raw_half_width(4.0, 20, 40, 60, FitQuantity::linear), "1.338");
  EXPECT_DIGITS(raw_half_width(4.0, 25, 40, 60, FitQuantity::linear), "1.362");
  EXPECT_DIGITS(raw_half_width(4.0, 30, 40, 60, FitQuantity::linear), "1.392");
  EXPECT_DIGITS(raw_half_width(5.0, 25, 40, 60, FitQuantity::linear), "1.679");
  // r_in = 30, r_out = 50: the default window is the thesis' 35..48 d.
  EXPECT_DIGITS(raw_half_width(4.0, 25, 30, 50, FitQuantity::linear), "1.335");
  EXPECT_DIGITS(raw_half_width(3.0, 20, 30, 50, FitQuantity::linear), "1.004");
  EXPECT_DIGITS(raw_half_width(3.0, 25, 30, 50, FitQuantity::linear), "1.019");
  EXPECT_DIGITS(raw_half_width(3.0, 30, 30, 50, FitQuantity::linear), "1.037");
}

TEST(CouetteSolution, HalfWidthIsNearTheDriftDiffusionLength) {
  // docs/physics/sfr.md §5.6: b lies within a few per cent of Ls ln2 / 2 and grows slowly with phi.
  double previous = 0.0;
  for (double phi : {20.0, 22.0, 24.0, 25.0, 26.0, 28.0, 30.0}) {
    const double b = raw_half_width(3.0, phi, 40, 60, sfr::FitQuantity::linear);
    EXPECT_NEAR(b / (3.0 * std::numbers::ln2 / 2.0), 1.0, 0.03);
    EXPECT_GT(b, previous);
    previous = b;
  }
}

TEST(CouetteSolution, AlternativeDriftRulesGiveTheQuotedRanges) {
  // docs/physics/sfr.md §3.4: the ends of the half-width ranges over phi = 20..30 deg (Ls = 3 d), to the digits given.
  using sfr::DriftRule;
  const auto b = [](double phi, DriftRule rule) { return raw_half_width(3.0, phi, 40, 60, sfr::FitQuantity::linear, rule); };
  EXPECT_DIGITS(b(20, DriftRule::slip_projection), "1.019");
  EXPECT_DIGITS(b(30, DriftRule::slip_projection), "1.059");
  EXPECT_DIGITS(b(20, DriftRule::principal_axis), "1.108");
  EXPECT_DIGITS(b(30, DriftRule::principal_axis), "1.159");
  EXPECT_DIGITS(b(20, DriftRule::stress_squared), "1.053");
  EXPECT_DIGITS(b(30, DriftRule::stress_squared), "1.118");
  EXPECT_DIGITS(b(20, DriftRule::cross_paired), "1.31");
  EXPECT_DIGITS(b(30, DriftRule::cross_paired), "1.35");
}

sfr::CouettePrediction illustration() {
  // docs/physics/sfr.md §5.7: Ls = 4 d, phi = 25 deg, sw = 1 d, R_o = 2 d.
  sfr::CouetteParams p;
  p.Ls = 4.0;
  p.influence.sw = 1.0;
  p.overlap = 2.0;
  std::vector<double> radii;  // whole and half radii, where docs/physics/sfr.md prints the table
  for (int k = 1; k <= 38; ++k) radii.push_back(40.0 + 0.5 * k);
  return sfr::couette_prediction(p, radii);
}

double at(const sfr::Profile& profile, double r) {
  for (std::size_t i = 0; i < profile.size(); ++i) {
    if (std::abs(profile.position[i] - r) < 1e-9) return profile.value[i];
  }
  ADD_FAILURE() << "no sample at r = " << r;
  return 0.0;
}

TEST(CouetteSolution, ReproducesTheWallHypothesisIllustration) {
  const sfr::CouettePrediction prediction = illustration();
  const struct {
    double r;
    const char *raw, *h1, *h2;
  } rows[] = {{41, "0.606", "0.986", "0.628"},
              {42, "0.367", "0.879", "0.409"},
              {44, "0.135", "0.428", "0.152"},
              {46, "0.049", "0.158", "0.055"},
              {50, "0.0065", "0.021", "0.0073"}};
  for (const auto& row : rows) {
    EXPECT_DIGITS(at(prediction.raw_linear, row.r), row.raw) << row.r;
    EXPECT_DIGITS(at(prediction.h1.linear, row.r), row.h1) << row.r;
    EXPECT_DIGITS(at(prediction.h2.linear, row.r), row.h2) << row.r;
  }
}

TEST(CouetteSolution, H2DecaysFasterThanH1NearTheWall) {
  const sfr::CouettePrediction prediction = illustration();
  for (double r = 40.5; r <= 44.0; r += 0.5) {
    const double h1 = std::log(at(prediction.h1.linear, r) / at(prediction.h1.linear, r + 0.5));
    const double h2 = std::log(at(prediction.h2.linear, r) / at(prediction.h2.linear, r + 0.5));
    EXPECT_GT(h2, h1) << r;
  }
  // H1 is flat next to the wall: its u* is the wall's rigid rotation out to r_in + R_o.
  EXPECT_GT(at(prediction.h1.linear, 41.0), 0.95);
}

TEST(CouetteSolution, HypothesesAgreeInTheBulkUpToTheContinuityConstant) {
  // Away from both overlap layers u*_H1 = A U and u*_H2 = U, and smoothing is linear, so the ratio is A
  // exactly up to what the Gaussian (sw = 1 d) carries from the layers: exp(-(r - 42)^2/2) against a local
  // velocity smaller by 2^(-(r-42)/b), below 1e-5 relative for 47 <= r <= 53.
  const sfr::CouettePrediction prediction = illustration();
  const double a = prediction.h1.continuity_constant;
  EXPECT_GT(a, 1.0);
  for (double r = 47.0; r <= 53.0; r += 0.5) {
    EXPECT_NEAR(at(prediction.h1.linear, r) / at(prediction.h2.linear, r), a, 1e-5 * a) << r;
  }
}

TEST(CouetteSolution, SmoothingChangesTheHalfWidthOnlySlightly) {
  // docs/physics/sfr.md §6.2 sensitivity: with sw <= 1.5 d, H2 raises b by <= 0.5 % and H1 lowers it, because
  // its outer layer sets u* = 0 beyond 58 d. How much H1 lowers b depends on how close the last
  // sample lies to 58 d: with the d/2 bin centres (last one 57.75 d) it is 1.0-1.3 %, the bound below;
  // with samples at r_in + k/2 and the open window (last one 57.5 d) it is under 0.9 %.
  for (double sw : {0.5, 1.0, 1.5}) {
    sfr::CouetteParams p;
    p.Ls = 4.0;
    p.influence.sw = sw;
    const sfr::CouettePrediction prediction = sfr::couette_prediction(p);
    const double raw = prediction.raw_fit_linear.half_width;
    EXPECT_LE(prediction.h1.fit_linear.half_width, raw);
    EXPECT_GT(prediction.h1.fit_linear.half_width, 0.985 * raw);
    EXPECT_GE(prediction.h2.fit_linear.half_width, raw);
    EXPECT_LT(prediction.h2.fit_linear.half_width, 1.005 * raw);
  }
}

TEST(CouetteSolution, PredictionRecordsItsOptionsAndDefaults) {
  const sfr::CouettePrediction prediction = sfr::couette_prediction({});
  EXPECT_EQ(prediction.params.wall, sfr::WallHypothesis::H1);
  EXPECT_EQ(prediction.params.fit_quantity, sfr::FitQuantity::linear);
  EXPECT_DOUBLE_EQ(prediction.params.influence.sw, 1.0);  // Ls/4
  EXPECT_DOUBLE_EQ(prediction.params.overlap, 2.0);       // Ls/2
  EXPECT_DOUBLE_EQ(prediction.params.fit_window.lo, 45.0);
  EXPECT_DOUBLE_EQ(prediction.params.fit_window.hi, 58.0);
  EXPECT_DOUBLE_EQ(prediction.half_width(), prediction.h1.fit_linear.half_width);
  EXPECT_EQ(prediction.h1.fit_angular.quantity, sfr::FitQuantity::angular);
  EXPECT_EQ(prediction.raw_linear.coordinate, "r");
  EXPECT_EQ(prediction.raw_linear.quantity, "v_theta/v_w");
  EXPECT_EQ(prediction.h2.angular.quantity, "omega/omega_w");
  ASSERT_EQ(prediction.raw_linear.size(), 40u);  // centres of d/2 bins: 40.25, ..., 59.75
  EXPECT_DOUBLE_EQ(prediction.raw_linear.position.front(), 40.25);
  EXPECT_DOUBLE_EQ(prediction.raw_linear.position.back(), 59.75);
  EXPECT_EQ(prediction.raw_fit_linear.points, 26u);
}

TEST(CouetteSolution, HalfWidthHardlyDependsOnTheSampling) {
  // docs/physics/sfr.md §5.8: the raw-profile half-width does not depend on the sampling. Nodes r_in + k/2 over the
  // closed window [45, 58] (27 points) against the default d/2 bin centres (26 points): the difference is
  // ~1e-4 d, below the printed digits.
  sfr::CouetteParams p;
  p.Ls = 3.0;
  std::vector<double> nodes;
  for (int k = 0; k <= 40; ++k) nodes.push_back(40.0 + 0.5 * k);
  p.fit_window = {44.999, 58.001};
  const sfr::CouettePrediction on_nodes = sfr::couette_prediction(p, nodes);
  ASSERT_EQ(on_nodes.raw_linear.position, nodes);
  EXPECT_EQ(on_nodes.raw_fit_linear.points, 27u);
  EXPECT_DOUBLE_EQ(on_nodes.raw_linear.value.front(), 1.0);  // U(r_in) = 1 by its normalisation
  sfr::CouetteParams defaults;
  defaults.Ls = 3.0;
  EXPECT_NEAR(on_nodes.raw_fit_linear.half_width, sfr::couette_prediction(defaults).raw_fit_linear.half_width, 2e-4);
  EXPECT_THROW(sfr::couette_prediction(p, {39.0, 50.0}), sfr::ParameterError);
}

}  // namespace
