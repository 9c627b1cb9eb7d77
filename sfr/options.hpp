#pragma once
// The named model choices of the SFR module (docs/physics/sfr.md §3.4, §3.5, §5.7, §5.8, §8). Each is an enum with a
// canonical spelling, so that every result can record which choice produced it and a configuration can
// select another one without code changes.
#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

namespace sfr {

// How the spot drift direction follows from the imbalance force F (docs/physics/sfr.md §3.4 b). Provisional (S1).
enum class DriftRule {
  slip_projection,  // G = (F.a)a + (F.b)b = (sigma/p) F  (default)
  principal_axis,   // G = e1 (e1.F), e1 the major principal direction
  stress_squared,   // G = (sigma/p)^2 F
  cross_paired,     // G = (F.b)a + (F.a)b: each slip direction weighted by the other's projection
};

// Which stress is released inside a spot when it fluidises (docs/physics/sfr.md §3.4 a).
enum class ImbalanceForce {
  deviatoric,     // F ~ f - grad p  (default)
  shear_traction, // F ~ f - cos^2(phi) grad p
};

// Shape of the influence function w that turns spot motion into particle motion (docs/physics/sfr.md §3.5, S2).
enum class InfluenceKind {
  gaussian,  // normalised isotropic Gaussian of standard deviation sw, truncated at cutoff*sw (default)
  disc,      // uniform disc, diameter Ls by default
};

// What happens to spots that overlap a wall (docs/physics/sfr.md §5.7, S3).
enum class WallHypothesis {
  H1,  // u* equals the wall velocity wherever a spot overlaps the wall (default for comparisons)
  H2,  // the wall interior is a bath of non-diffusing spots moving with the wall
};

// Which velocity a Couette half-width is fitted to (docs/physics/sfr.md §5.8, S4; docs/physics/dem.md §7 D9).
enum class FitQuantity {
  linear,   // v_theta / v_w  (default)
  angular,  // omega / omega_w
};

// Which spot-density equation the silo solution solves (docs/physics/sfr.md §4.3).
enum class SiloEquation {
  full,       // d_z rho = (Ls/2)(rho_xx + rho_zz)  (default)
  parabolic,  // d_z rho = (Ls/2) rho_xx, the kinematic model
};

template <class Enum>
struct EnumNames;

template <>
struct EnumNames<DriftRule> {
  static constexpr std::string_view option = "drift_rule";
  static constexpr std::array<std::pair<DriftRule, std::string_view>, 4> values{{
      {DriftRule::slip_projection, "slip_projection"},
      {DriftRule::principal_axis, "principal_axis"},
      {DriftRule::stress_squared, "stress_squared"},
      {DriftRule::cross_paired, "cross_paired"},
  }};
};

template <>
struct EnumNames<ImbalanceForce> {
  static constexpr std::string_view option = "imbalance_force";
  static constexpr std::array<std::pair<ImbalanceForce, std::string_view>, 2> values{{
      {ImbalanceForce::deviatoric, "deviatoric"},
      {ImbalanceForce::shear_traction, "shear_traction"},
  }};
};

template <>
struct EnumNames<InfluenceKind> {
  static constexpr std::string_view option = "influence";
  static constexpr std::array<std::pair<InfluenceKind, std::string_view>, 2> values{{
      {InfluenceKind::gaussian, "gaussian"},
      {InfluenceKind::disc, "disc"},
  }};
};

template <>
struct EnumNames<WallHypothesis> {
  static constexpr std::string_view option = "wall";
  static constexpr std::array<std::pair<WallHypothesis, std::string_view>, 2> values{{
      {WallHypothesis::H1, "H1"},
      {WallHypothesis::H2, "H2"},
  }};
};

template <>
struct EnumNames<FitQuantity> {
  static constexpr std::string_view option = "fit_quantity";
  static constexpr std::array<std::pair<FitQuantity, std::string_view>, 2> values{{
      {FitQuantity::linear, "linear"},
      {FitQuantity::angular, "angular"},
  }};
};

template <>
struct EnumNames<SiloEquation> {
  static constexpr std::string_view option = "equation";
  static constexpr std::array<std::pair<SiloEquation, std::string_view>, 2> values{{
      {SiloEquation::full, "full"},
      {SiloEquation::parabolic, "parabolic"},
  }};
};

template <class Enum>
std::string to_string(Enum value) {
  for (const auto& [candidate, name] : EnumNames<Enum>::values) {
    if (candidate == value) return std::string(name);
  }
  throw std::logic_error("sfr: enum value without a name");
}

// The accepted spellings, e.g. "slip_projection|principal_axis|stress_squared|cross_paired".
template <class Enum>
std::string allowed_values() {
  std::string list;
  for (const auto& [candidate, name] : EnumNames<Enum>::values) {
    if (!list.empty()) list += '|';
    list += name;
  }
  return list;
}

}  // namespace sfr
