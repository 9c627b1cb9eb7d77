// Spot drift and diffusion from the stress (docs/physics/sfr.md §3.3-3.4, §4.2, §5.5). The drift direction is algebra
// on O(1) quantities: tolerances are a few ulps unless a finite difference is involved.
#include "expect_digits.hpp"

#include "sfr/couette_spot_density.hpp"
#include "sfr/couette_stress.hpp"
#include "sfr/drift.hpp"
#include "sfr/silo_stress.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

constexpr double degree = std::numbers::pi / 180.0;
const sfr::DriftRule all_rules[] = {sfr::DriftRule::slip_projection, sfr::DriftRule::principal_axis,
                                    sfr::DriftRule::stress_squared, sfr::DriftRule::cross_paired};
const sfr::ImbalanceForce all_forces[] = {sfr::ImbalanceForce::deviatoric, sfr::ImbalanceForce::shear_traction};

TEST(SpotCoefficients, AreTheThesisValues) {
  const sfr::SpotCoefficients spots{4.0, 0.5};
  EXPECT_DOUBLE_EQ(spots.drift_speed(), 8.0);   // Ls/dt
  EXPECT_DOUBLE_EQ(spots.diffusivity(), 16.0);  // Ls^2/(2 dt), not Ls^2/(4 dt)
  EXPECT_DOUBLE_EQ(spots.drift_diffusion_length(), 2.0);
}

TEST(Drift, IsUniformlyUpwardInTheSiloForEveryRuleAndForce) {
  for (double phi_deg : {15.0, 25.0, 40.0}) {
    const sfr::SiloStress stress(phi_deg * degree, 62.2);
    for (auto rule : all_rules) {
      for (auto force : all_forces) {
        const sfr::DriftField drift(stress, {4.0, 1.0}, {rule, force});
        for (const Eigen::Vector2d& x : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(-50.0, 30.0),
                                        Eigen::Vector2d(10.0, 62.2)}) {
          const sfr::DriftDirection d = drift.direction(x);
          ASSERT_TRUE(d.defined);
          EXPECT_NEAR(d.direction.x(), 0.0, 1e-15);
          EXPECT_NEAR(d.direction.y(), 1.0, 1e-15);
          EXPECT_NEAR(drift.drift(x).norm(), 4.0, 1e-14);
        }
      }
    }
  }
}

TEST(Drift, DeviatoricImbalanceIsTheDivergenceOfTheDeviatoricStress) {
  // F = f - grad p = div(sigma - p I): checked by differences on the Couette field (docs/physics/sfr.md §3.4 a).
  const sfr::CouetteStressField field(sfr::CouetteStress(25.0 * degree, 40.0));
  for (double r : {41.0, 48.0, 57.0}) {
    const Eigen::Vector2d x(r * std::cos(0.4), r * std::sin(0.4));
    const double h = 1e-3;
    Eigen::Vector2d divergence = Eigen::Vector2d::Zero();
    for (int axis = 0; axis < 2; ++axis) {
      const Eigen::Vector2d e = Eigen::Vector2d::Unit(axis);
      const auto dev = [&](const Eigen::Vector2d& y) {
        const Eigen::Matrix2d sigma = field.stress_tensor(y);
        return Eigen::Matrix2d(sigma - 0.5 * sigma.trace() * Eigen::Matrix2d::Identity());
      };
      const Eigen::Matrix2d d = (dev(x - 2 * h * e) - dev(x + 2 * h * e) + 8.0 * (dev(x + h * e) - dev(x - h * e))) / (12 * h);
      divergence += d.col(axis);
    }
    const Eigen::Vector2d force =
        sfr::imbalance_force(field.body_force(x), field.pressure_gradient(x), field.friction_angle(),
                             sfr::ImbalanceForce::deviatoric);
    EXPECT_LT((divergence - force).norm(), 1e-8 * force.norm() + 1e-12);
  }
}

TEST(Drift, RulesMatchTheirSlipLineDefinitions) {
  const double phi = 28.0 * degree;
  const double psi = 0.9;
  const Eigen::Vector2d force(0.3, -1.1);
  const sfr::SlipDirections slip = sfr::slip_directions(psi, phi);
  const Eigen::Vector2d projection = force.dot(slip.alpha) * slip.alpha + force.dot(slip.beta) * slip.beta;
  const Eigen::Vector2d crossed = force.dot(slip.beta) * slip.alpha + force.dot(slip.alpha) * slip.beta;
  const Eigen::Matrix2d sigma_over_p = sfr::limit_state_stress({1.0, psi}, phi);
  const Eigen::Vector2d major(std::cos(psi), std::sin(psi));
  const auto displacement = [&](sfr::DriftRule rule) -> Eigen::Vector2d { return sfr::displacement_operator(psi, phi, rule) * force; };
  EXPECT_LT((displacement(sfr::DriftRule::slip_projection) - projection).norm(), 1e-14);
  EXPECT_LT((displacement(sfr::DriftRule::slip_projection) - sigma_over_p * force).norm(), 1e-14);
  EXPECT_LT((displacement(sfr::DriftRule::cross_paired) - crossed).norm(), 1e-14);
  EXPECT_LT((displacement(sfr::DriftRule::stress_squared) - sigma_over_p * sigma_over_p * force).norm(), 1e-14);
  EXPECT_LT((displacement(sfr::DriftRule::principal_axis) - major * major.dot(force)).norm(), 1e-14);
  // The spot steps against the particle displacement.
  const sfr::DriftDirection d =
      sfr::drift_direction({2.0, psi}, phi, -force, Eigen::Vector2d::Zero(), sfr::DriftOptions{});
  EXPECT_LT((d.direction + projection.normalized()).norm(), 1e-14);
}

TEST(Drift, IsUndefinedAndFlaggedInAHydrostaticState) {
  // f = grad p: the deviatoric stress carries nothing, F = 0.
  const sfr::DriftDirection d = sfr::drift_direction({3.0, 0.4}, 25.0 * degree, Eigen::Vector2d(0.0, -1.0),
                                                     Eigen::Vector2d(0.0, -1.0), sfr::DriftOptions{});
  EXPECT_FALSE(d.defined);
  EXPECT_EQ(d.direction, Eigen::Vector2d::Zero());
}

TEST(Drift, PointsInwardAndAgainstTheWallInTheCouetteCell) {
  for (double phi_deg : {20.0, 25.0, 30.0}) {
    const double phi = phi_deg * degree;
    const sfr::CouetteStress stress(phi, 40.0);
    const sfr::CouetteStressField field(stress);
    const sfr::CouetteSpotDensity density(stress, 60.0, {4.0, 1.0}, {});
    // Tilt phi exactly at the fully rough wall.
    EXPECT_NEAR(density.tilt(40.0), phi, 1e-13);
    for (auto force : all_forces) {
      const sfr::DriftField drift(field, {4.0, 1.0}, {sfr::DriftRule::slip_projection, force});
      for (double r : {40.5, 45.0, 59.0}) {
        for (double theta : {0.0, 1.3, -2.9}) {
          const Eigen::Vector2d x(r * std::cos(theta), r * std::sin(theta));
          const Eigen::Vector2d e_r = x / r;
          const Eigen::Vector2d e_theta(-e_r.y(), e_r.x());
          const Eigen::Vector2d d = drift.direction(x).direction;
          EXPECT_LT(d.dot(e_r), 0.0);      // inward
          EXPECT_LT(d.dot(e_theta), 0.0);  // against the wall's +theta motion
          // tan(delta) = sigma_rt / sigma_rr (docs/physics/sfr.md §5.5), and the 1D solution sees the same drift.
          const sfr::PolarStress s = stress.at(r);
          EXPECT_NEAR(std::atan2(-d.dot(e_theta), -d.dot(e_r)), std::atan(s.sigma_rt / s.sigma_rr), 1e-12);
          EXPECT_NEAR(density.tilt(r), std::atan(s.sigma_rt / s.sigma_rr), 1e-12);
        }
      }
    }
  }
}

TEST(Drift, ReproducesTheReferenceTilts) {
  const sfr::CouetteSpotDensity density(sfr::CouetteStress(25.0 * degree, 40.0), 60.0, {4.0, 1.0}, {});
  const struct {
    double r;
    const char* tilt;
  } rows[] = {{40.0, "25.0000"}, {40.5, "24.3863"}, {41.0, "23.8239"}, {42.0, "22.7992"},
              {45.0, "20.2557"}, {50.0, "17.1018"}, {55.0, "14.7687"}, {60.0, "12.9600"}};
  for (const auto& row : rows) EXPECT_DIGITS(density.tilt(row.r) / degree, row.tilt);
  const sfr::CouetteSpotDensity low(sfr::CouetteStress(20.0 * degree, 40.0), 60.0, {4.0, 1.0}, {});
  EXPECT_DIGITS(low.tilt(45.0) / degree, "16.165");
  EXPECT_DIGITS(low.tilt(50.0) / degree, "13.574");
  EXPECT_DIGITS(low.tilt(60.0) / degree, "10.166");
  const sfr::CouetteSpotDensity high(sfr::CouetteStress(30.0 * degree, 40.0), 60.0, {4.0, 1.0}, {});
  EXPECT_DIGITS(high.tilt(45.0) / degree, "24.339");
  EXPECT_DIGITS(high.tilt(50.0) / degree, "20.641");
  EXPECT_DIGITS(high.tilt(60.0) / degree, "15.797");
}

}  // namespace
