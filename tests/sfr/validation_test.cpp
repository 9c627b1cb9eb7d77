// Parameter validation: every bad value is refused with the parameter named and the reason given.
#include "sfr/couette_prediction.hpp"
#include "sfr/parameter_error.hpp"
#include "sfr/parse_option.hpp"
#include "sfr/silo_prediction.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

template <class Params>
void expect_refused(const Params& params, const std::string& parameter, const std::string& reason_part) {
  try {
    sfr::validate(params);
    ADD_FAILURE() << "accepted a bad " << parameter;
  } catch (const sfr::ParameterError& error) {
    EXPECT_EQ(error.parameter(), parameter);
    EXPECT_NE(error.reason().find(reason_part), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find(parameter), std::string::npos);
  }
}

TEST(Validation, CouetteParametersAreChecked) {
  sfr::CouetteParams p;
  EXPECT_NO_THROW(sfr::validate(p));
  for (double phi : {0.0, 90.0, 95.0, -3.0}) {
    p = {};
    p.phi_deg = phi;
    expect_refused(p, "phi_deg", "(0, 90) degrees");
  }
  p = {};
  p.Ls = 0.0;
  expect_refused(p, "Ls", "positive");
  p = {};
  p.r_in = 60.0;
  p.r_out = 40.0;
  expect_refused(p, "r_out", "exceed");
  p = {};
  p.r_in = 50.0;
  p.r_out = 50.0;
  expect_refused(p, "r_out", "exceed");
  p = {};
  p.fit_window = {30.0, 50.0};
  expect_refused(p, "fit_window", "outside the gap");
  p = {};
  p.fit_window = {50.0, 62.0};
  expect_refused(p, "fit_window", "outside the gap");
  p = {};
  p.fit_window = {50.0, 48.0};
  expect_refused(p, "fit_window", "lo < hi");
  p = {};
  p.r_out = 45.0;  // too narrow for the default window rule
  expect_refused(p, "fit_window", "default");
  p = {};
  p.influence.sw = -1.0;
  expect_refused(p, "sw", "positive");
  p = {};
  p.overlap = 10.0;
  expect_refused(p, "overlap", "[0, (r_out - r_in)/2)");
  EXPECT_THROW(sfr::couette_prediction(p), sfr::ParameterError);
}

TEST(Validation, DefaultFitWindowFollowsTheThesis) {
  EXPECT_DOUBLE_EQ(sfr::default_couette_fit_window(40, 60).lo, 45.0);
  EXPECT_DOUBLE_EQ(sfr::default_couette_fit_window(40, 60).hi, 58.0);
  EXPECT_DOUBLE_EQ(sfr::default_couette_fit_window(30, 50).lo, 35.0);
  EXPECT_DOUBLE_EQ(sfr::default_couette_fit_window(30, 50).hi, 48.0);
  EXPECT_DOUBLE_EQ(sfr::default_couette_fit_window(40, 80).hi, 58.0);  // same length in a wider cell
  EXPECT_DOUBLE_EQ(sfr::default_couette_fit_window(40, 55).hi, 53.0);
}

TEST(Validation, NamedOptionsAreParsedOrRefused) {
  EXPECT_EQ(sfr::parse_option<sfr::WallHypothesis>("H2"), sfr::WallHypothesis::H2);
  EXPECT_EQ(sfr::parse_option<sfr::DriftRule>("cross_paired"), sfr::DriftRule::cross_paired);
  EXPECT_EQ(sfr::parse_option<sfr::ImbalanceForce>("shear_traction"), sfr::ImbalanceForce::shear_traction);
  EXPECT_EQ(sfr::parse_option<sfr::FitQuantity>("angular"), sfr::FitQuantity::angular);
  EXPECT_EQ(sfr::parse_option<sfr::InfluenceKind>("disc"), sfr::InfluenceKind::disc);
  EXPECT_EQ(sfr::parse_option<sfr::SiloEquation>("parabolic"), sfr::SiloEquation::parabolic);
  try {
    sfr::parse_option<sfr::WallHypothesis>("H3");
    ADD_FAILURE() << "accepted H3";
  } catch (const sfr::ParameterError& error) {
    EXPECT_EQ(error.parameter(), "wall");
    EXPECT_NE(error.reason().find("H1|H2"), std::string::npos);
  }
  EXPECT_THROW(sfr::parse_option<sfr::DriftRule>("along_force"), sfr::ParameterError);
  for (auto rule : {sfr::DriftRule::slip_projection, sfr::DriftRule::principal_axis, sfr::DriftRule::stress_squared,
                    sfr::DriftRule::cross_paired}) {
    EXPECT_EQ(sfr::parse_option<sfr::DriftRule>(sfr::to_string(rule)), rule);
  }
}

TEST(Validation, SiloParametersAreChecked) {
  sfr::SiloParams p;
  EXPECT_NO_THROW(sfr::validate(p));
  p.phi_deg = 90.0;
  expect_refused(p, "phi_deg", "(0, 90) degrees");
  p = {};
  p.Ls = -4.0;
  expect_refused(p, "Ls", "positive");
  p = {};
  p.orifice_half_width = 80.0;
  expect_refused(p, "orifice_half_width", "[0, L)");
  p = {};
  p.heights = {10.0, 0.0};
  expect_refused(p, "heights", "(0, z_s]");
  p = {};
  p.heights = {};
  expect_refused(p, "heights", "at least one");
  p = {};
  p.x_bin = 0.7;
  expect_refused(p, "x_bin", "divide");
  p = {};
  p.wall_half_width = 0.0;
  expect_refused(p, "wall_half_width", "positive");
}

}  // namespace
