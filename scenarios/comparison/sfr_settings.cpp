#include "scenarios/comparison/sfr_settings.hpp"

#include "sfr/parse_option.hpp"

namespace sfrdem::scenarios {

using io::Range;

io::Schema sfr_schema() {
  io::Schema s;
  s.number("sfr.Ls", 4.0, "d", Range::positive(), "spot size (the thesis chose 4 d; it is not fitted)");
  s.number("sfr.phi", 25.0, "degrees", {0.0, 90.0, true, true}, "internal friction angle of the Mohr-Coulomb stress");
  s.text("sfr.drift_rule", "slip_projection", {"slip_projection", "principal_axis", "stress_squared", "cross_paired"},
         "how the stress sets the spot drift (docs/physics/sfr.md 3.4; provisional)");
  s.text("sfr.imbalance_force", "deviatoric", {"deviatoric", "shear_traction"}, "the spot's imbalance force (docs/physics/sfr.md 3.4)");
  s.text("sfr.influence", "gaussian", {"gaussian", "disc"}, "influence function turning spot motion into particle motion");
  s.nullable_number("sfr.sw", "d", Range::positive(), "Gaussian influence width; null: Ls/4");
  s.text("sfr.wall", "H1", {"H1", "H2"}, "Couette wall hypothesis reported by default (both are computed)");
  s.text("sfr.fit_quantity", "linear", {"linear", "angular"},
         "Couette half-width fitted to v_theta/v_w or omega/omega_w (both are reported)");
  s.text("sfr.equation", "full", {"full", "parabolic"}, "silo spot-density equation: full elliptic or parabolic limit");
  return s;
}

sfr::DriftOptions drift_options(const io::Config& c) {
  sfr::DriftOptions d;
  d.rule = sfr::parse_option<sfr::DriftRule>(c.text("sfr.drift_rule"));
  d.imbalance_force = sfr::parse_option<sfr::ImbalanceForce>(c.text("sfr.imbalance_force"));
  return d;
}

sfr::InfluenceOptions influence_options(const io::Config& c) {
  sfr::InfluenceOptions w;
  w.kind = sfr::parse_option<sfr::InfluenceKind>(c.text("sfr.influence"));
  if (!c.is_null("sfr.sw")) w.sw = c.number("sfr.sw");
  return w;
}

nlohmann::json sfr_options_json(const io::Config& c) { return c.json()["sfr"]; }

}  // namespace sfrdem::scenarios
