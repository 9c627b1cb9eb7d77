// Mohr-Coulomb limit-state stress in Sokolovskii variables (docs/physics/sfr.md §2). Everything here is algebra, so
// the tolerances are a few ulps of the O(1) quantities involved.
#include "sfr/mohr_coulomb.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

constexpr double degree = std::numbers::pi / 180.0;
constexpr double exact = 1e-14;

TEST(MohrCoulomb, ComponentsMatchSokolovskiiForm) {
  const double phi = 25.0 * degree;
  const double s = std::sin(phi);
  const sfr::SokolovskiiStress stress{2.5, 0.7};
  const Eigen::Matrix2d sigma = sfr::limit_state_stress(stress, phi);
  EXPECT_NEAR(sigma(0, 0), 2.5 * (1.0 + s * std::cos(1.4)), exact);
  EXPECT_NEAR(sigma(1, 1), 2.5 * (1.0 - s * std::cos(1.4)), exact);
  EXPECT_NEAR(sigma(0, 1), 2.5 * s * std::sin(1.4), exact);
  EXPECT_EQ(sigma(0, 1), sigma(1, 0));
}

TEST(MohrCoulomb, EveryLimitStateIsAtIncipientYield) {
  for (double phi_deg : {5.0, 20.0, 25.0, 30.0, 45.0, 60.0}) {
    for (double psi : {0.0, 0.3, 1.2, 2.0, 3.0}) {
      const double phi = phi_deg * degree;
      const Eigen::Matrix2d sigma = sfr::limit_state_stress({1.7, psi}, phi);
      EXPECT_NEAR(sfr::yield_residual(sigma, phi), 0.0, exact) << phi_deg << " " << psi;
      // Tensor form |T0|/sqrt(2) = p sin(phi), T = -sigma.
      const Eigen::Matrix2d deviator = -(sigma - 0.5 * sigma.trace() * Eigen::Matrix2d::Identity());
      EXPECT_NEAR(deviator.norm() / std::sqrt(2.0), 1.7 * std::sin(phi), exact);
    }
  }
}

TEST(MohrCoulomb, MohrCircleRecoversPressureAndMajorAngle) {
  const double phi = 30.0 * degree;
  for (double psi : {0.1, 0.9, 1.6, 2.5, 3.1}) {
    const sfr::MohrCircle circle = sfr::mohr_circle(sfr::limit_state_stress({3.0, psi}, phi));
    EXPECT_NEAR(circle.centre, 3.0, exact);
    EXPECT_NEAR(circle.radius, 3.0 * std::sin(phi), exact);
    EXPECT_NEAR(circle.psi, psi, 1e-13);
    // The major principal direction carries the largest compression p (1 + s).
    const Eigen::Vector2d major(std::cos(psi), std::sin(psi));
    EXPECT_NEAR(major.dot(sfr::limit_state_stress({3.0, psi}, phi) * major), 3.0 * (1.0 + std::sin(phi)), 1e-13);
  }
}

TEST(MohrCoulomb, SlipDirectionsAreSymmetricAboutMajorAxisAndSumToStressOverP) {
  const double phi = 25.0 * degree;
  const double psi = 0.8;
  const sfr::SlipDirections slip = sfr::slip_directions(psi, phi);
  const Eigen::Vector2d major(std::cos(psi), std::sin(psi));
  EXPECT_NEAR(std::acos(slip.alpha.dot(slip.beta)), std::numbers::pi / 2.0 - phi, 1e-13);
  EXPECT_NEAR(slip.alpha.dot(major), slip.beta.dot(major), exact);
  const Eigen::Matrix2d sum = slip.alpha * slip.alpha.transpose() + slip.beta * slip.beta.transpose();
  EXPECT_LT((sum - sfr::limit_state_stress({1.0, psi}, phi)).norm(), exact);
}

TEST(MohrCoulomb, SlipPlanesCarryTheFrictionLimit) {
  // On a slip plane sigma_n = p cos^2(phi) and |tau| = p sin(phi) cos(phi), so |tau|/sigma_n = tan(phi);
  // on every other plane the ratio is smaller.
  const double phi = 28.0 * degree;
  const double p = 2.0;
  const double psi = 1.1;
  const Eigen::Matrix2d sigma = sfr::limit_state_stress({p, psi}, phi);
  const sfr::SlipDirections slip = sfr::slip_directions(psi, phi);
  for (const Eigen::Vector2d& direction : {slip.alpha, slip.beta}) {
    const Eigen::Vector2d normal(-direction.y(), direction.x());
    const sfr::PlaneTraction t = sfr::plane_traction(sigma, normal);
    EXPECT_NEAR(t.normal, p * std::cos(phi) * std::cos(phi), exact);
    EXPECT_NEAR(std::abs(t.shear), p * std::sin(phi) * std::cos(phi), exact);
  }
  for (int k = 0; k < 180; ++k) {
    const double angle = k * degree;
    const sfr::PlaneTraction t = sfr::plane_traction(sigma, {std::cos(angle), std::sin(angle)});
    EXPECT_LE(std::abs(t.shear) / t.normal, std::tan(phi) + 1e-13);
  }
}

}  // namespace
