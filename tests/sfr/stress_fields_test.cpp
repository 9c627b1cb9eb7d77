// Limit-state stress fields of the two benchmarks (docs/physics/sfr.md §4.1, §5.2-5.4, §6.2, §7).
//
// Tolerances: the balance residual uses fourth-order differences with h = 1e-3 d, so its truncation
// error is ~h^4 |sigma^(5)| (< 1e-10 even 0.2 d from the rough wall, where psi* ~ sqrt(r - r_in)) and its
// rounding ~eps/h ~ 1e-13: 1e-8 leaves a wide margin. The ODE is integrated with relative tolerance
// 1e-12, so closed form and ODE must agree far better than the 1e-8 asked for.
#include "expect_digits.hpp"

#include "sfr/couette_stress.hpp"
#include "sfr/couette_stress_ode.hpp"
#include "sfr/silo_stress.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace {

constexpr double degree = std::numbers::pi / 180.0;

TEST(SiloStress, SatisfiesBalanceAndYieldEverywhere) {
  const sfr::SiloStress stress(25.0 * degree, 62.2);
  for (double x : {-70.0, -3.0, 0.0, 12.0, 74.0}) {
    for (double z : {0.5, 10.0, 30.0, 61.0}) {
      const Eigen::Vector2d point(x, z);
      EXPECT_LT(sfr::balance_residual(stress, point, 1e-3).norm(), 1e-8);
      EXPECT_NEAR(sfr::yield_residual(stress.stress_tensor(point), stress.friction_angle()), 0.0, 1e-13);
      EXPECT_LT((sfr::finite_difference_pressure_gradient(stress, point, 1e-3) - stress.pressure_gradient(point)).norm(),
                1e-10);
    }
  }
}

TEST(SiloStress, VerticalMajorStressCarriesTheWeightWithoutWallShear) {
  const double phi = 25.0 * degree;
  const double s = std::sin(phi);
  const sfr::SiloStress stress(phi, 62.2);
  const Eigen::Matrix2d sigma = stress.stress_tensor({75.0, 20.0});
  EXPECT_NEAR(sigma(1, 1), 62.2 - 20.0, 1e-12);                          // sigma_zz = gamma (z_s - z)
  EXPECT_NEAR(sigma(0, 0), (62.2 - 20.0) * (1.0 - s) / (1.0 + s), 1e-12);  // Rankine active ratio
  EXPECT_NEAR(sigma(0, 1), 0.0, 1e-12);                                  // smooth walls
  EXPECT_NEAR(stress.stress({0.0, 62.2}).p, 0.0, 1e-14);                 // free surface
  const sfr::SlipDirections slip = sfr::slip_directions(stress.stress({0.0, 5.0}).psi, phi);
  // The uniform slip-line lattice at +-(pi/4 - phi/2) from the vertical.
  EXPECT_NEAR(std::acos(slip.alpha.dot(Eigen::Vector2d::UnitY())), std::numbers::pi / 4.0 - phi / 2.0, 1e-12);
  EXPECT_NEAR(std::acos(slip.beta.dot(Eigen::Vector2d::UnitY())), std::numbers::pi / 4.0 - phi / 2.0, 1e-12);
}

TEST(CouetteStress, ReproducesTheReferenceValuesAtTwentyFiveDegrees) {
  const sfr::CouetteStress stress(25.0 * degree, 40.0);
  const struct {
    double r;
    const char* psi;
    const char* pressure;
  } rows[] = {{40.0, "1.003564", "1"},        {40.5, "0.890699", "0.904042"}, {41.0, "0.844040", "0.868604"},
              {42.0, "0.779094", "0.822113"}, {45.0, "0.656776", "0.740460"}, {50.0, "0.534027", "0.661942"},
              {55.0, "0.452628", "0.609433"}, {60.0, "0.392793", "0.569543"}};
  for (const auto& row : rows) {
    EXPECT_DIGITS(stress.psi_star(row.r), row.psi);
    EXPECT_DIGITS(stress.pressure(row.r), row.pressure);
  }
  // docs/physics/sfr.md §5.3 quotes two more digits at 50 d.
  EXPECT_DIGITS(stress.psi_star(50.0), "0.5340275");
  EXPECT_DIGITS(stress.pressure(50.0), "0.6619424");
}

TEST(CouetteStress, ReproducesTheReferenceValuesAtOtherFrictionAngles) {
  const sfr::CouetteStress low(20.0 * degree, 40.0);
  EXPECT_DIGITS(low.psi_star(45.0), "0.616561");
  EXPECT_DIGITS(low.psi_star(50.0), "0.496577");
  EXPECT_DIGITS(low.psi_star(60.0), "0.359816");
  EXPECT_DIGITS(low.pressure(45.0), "0.786912");
  EXPECT_DIGITS(low.pressure(50.0), "0.717877");
  EXPECT_DIGITS(low.pressure(60.0), "0.633646");
  const sfr::CouetteStress high(30.0 * degree, 40.0);
  EXPECT_DIGITS(high.psi_star(45.0), "0.696868");
  EXPECT_DIGITS(high.psi_star(50.0), "0.571352");
  EXPECT_DIGITS(high.psi_star(60.0), "0.425729");
  EXPECT_DIGITS(high.pressure(45.0), "0.695135");
  EXPECT_DIGITS(high.pressure(50.0), "0.609234");
  EXPECT_DIGITS(high.pressure(60.0), "0.511670");
}

TEST(CouetteStress, ClosedFormAndOdeAgree) {
  for (double phi_deg : {10.0, 20.0, 25.0, 30.0, 40.0}) {
    for (double r_in : {30.0, 40.0, 55.0}) {
      const sfr::CouetteStress closed(phi_deg * degree, r_in);
      const sfr::CouetteStressOde ode(phi_deg * degree, r_in, r_in + 25.0);
      for (double offset : {0.0, 1e-6, 0.01, 0.3, 1.0, 4.7, 10.0, 18.0, 25.0}) {
        const double r = r_in + offset;
        EXPECT_NEAR(ode.psi_star(r), closed.psi_star(r), 1e-8) << phi_deg << " " << r_in << " " << r;
        EXPECT_NEAR(ode.pressure(r), closed.pressure(r), 1e-8) << phi_deg << " " << r_in << " " << r;
      }
    }
  }
}

TEST(CouetteStress, SatisfiesBalanceAndYieldAsACartesianField) {
  for (double phi_deg : {20.0, 25.0, 30.0}) {
    const sfr::CouetteStressField field(sfr::CouetteStress(phi_deg * degree, 40.0));
    for (double r : {40.2, 41.0, 45.0, 50.0, 59.0}) {
      for (double theta : {0.0, 0.7, 2.0, -2.5}) {
        const Eigen::Vector2d point(r * std::cos(theta), r * std::sin(theta));
        EXPECT_LT(sfr::balance_residual(field, point, 1e-3).norm(), 1e-8) << phi_deg << " " << r << " " << theta;
        EXPECT_NEAR(sfr::yield_residual(field.stress_tensor(point), field.friction_angle()), 0.0, 1e-13);
        EXPECT_LT((sfr::finite_difference_pressure_gradient(field, point, 1e-3) - field.pressure_gradient(point)).norm(),
                  1e-8);
      }
    }
  }
}

TEST(CouetteStress, RoughWallFirstIntegralsAndAsymptotics) {
  const double phi = 25.0 * degree;
  const double r_in = 40.0;
  const sfr::CouetteStress stress(phi, r_in);
  // Fully rough wall: psi*_w = pi/4 + phi/2 and |sigma_rt / sigma_rr| = tan(phi).
  EXPECT_NEAR(stress.wall_angle(), std::numbers::pi / 4.0 + phi / 2.0, 1e-15);
  const sfr::PolarStress wall = stress.at(r_in);
  EXPECT_NEAR(wall.sigma_rt / wall.sigma_rr, std::tan(phi), 1e-13);
  // Torque balance r^2 sigma_rt = const, and the physical branch: psi* and p fall outward.
  double previous_psi = stress.wall_angle();
  double previous_p = 1.0;
  for (double r = 40.25; r <= 80.0; r += 0.25) {
    const sfr::PolarStress here = stress.at(r);
    EXPECT_NEAR(r * r * here.sigma_rt, r_in * r_in * wall.sigma_rt, 1e-11 * r_in * r_in);
    EXPECT_LT(here.psi_star, previous_psi);
    EXPECT_LT(here.p, previous_p);
    previous_psi = here.psi_star;
    previous_p = here.p;
  }
  // Near the wall psi* = psi*_w - sqrt((r - r_in)/r_in) (1 + O(sqrt(r - r_in))).
  for (double delta : {1e-8, 1e-6, 1e-4}) {
    const double ratio = (stress.wall_angle() - stress.psi_star(r_in + delta)) / std::sqrt(delta / r_in);
    EXPECT_NEAR(ratio, 1.0, 3.0 * std::sqrt(delta / r_in)) << delta;
  }
  // Far field psi* ~ r^(-2/(1+s)).
  const double r1 = 1e4 * r_in;
  const double slope = std::log(stress.psi_star(2.0 * r1) / stress.psi_star(r1)) / std::log(2.0);
  EXPECT_NEAR(slope, -2.0 / (1.0 + std::sin(phi)), 1e-6);
  // The ODE of §5.3 in r, checked by differences away from the wall.
  for (double r : {42.0, 50.0, 58.0}) {
    const double h = 1e-4;
    const double numeric = (stress.psi_star(r + h) - stress.psi_star(r - h)) / (2.0 * h);
    EXPECT_NEAR(numeric, stress.psi_star_derivative(r), 1e-8);
  }
  EXPECT_THROW(stress.psi_star(39.9), std::domain_error);
  EXPECT_NEAR(stress.radius(stress.psi_star(47.3)), 47.3, 1e-12);
}

}  // namespace
