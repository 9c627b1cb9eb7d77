#include "sfr/couette_prediction.hpp"

#include "sfr/couette_spot_density.hpp"
#include "sfr/couette_wall_model.hpp"
#include "sfr/parameter_error.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sfr {

namespace {

constexpr double degree = std::numbers::pi / 180.0;

// Centres of bins of width `spacing` tiling [r_in, r_out], as the d/2 bins of the DEM probe: no sample sits
// on a fit-window end, so the protocol is the same whichever way the window's ends are read.
std::vector<double> bin_centres(double r_in, double r_out, double spacing) {
  const auto bins = static_cast<std::size_t>(std::llround((r_out - r_in) / spacing));
  std::vector<double> r(bins);
  for (std::size_t k = 0; k < bins; ++k) r[k] = r_in + spacing * (static_cast<double>(k) + 0.5);
  return r;
}

Profile make_profile(const std::vector<double>& r, std::string quantity) {
  Profile profile;
  // Strings are built, not assigned from literals: GCC 12 -O3 reports a false -Wrestrict on the latter.
  profile.coordinate = std::string(1, 'r');
  profile.quantity = std::move(quantity);
  profile.position = r;
  profile.value.assign(r.size(), 0.0);
  return profile;
}

}  // namespace

FitWindow default_couette_fit_window(double r_in, double r_out) {
  return {r_in + 5.0, std::min(r_in + 18.0, r_out - 2.0)};
}

void validate(const CouetteParams& params) {
  if (!(params.phi_deg > 0.0 && params.phi_deg < 90.0)) {
    throw ParameterError("phi_deg", std::string("must lie in (0, 90) degrees, got ") + format_number(params.phi_deg));
  }
  if (!(params.Ls > 0.0) || !std::isfinite(params.Ls)) {
    throw ParameterError("Ls", std::string("must be positive, got ") + format_number(params.Ls));
  }
  if (!(params.dt > 0.0) || !std::isfinite(params.dt)) {
    throw ParameterError("dt", std::string("must be positive, got ") + format_number(params.dt));
  }
  if (!(params.r_in > 0.0) || !std::isfinite(params.r_in)) {
    throw ParameterError("r_in", std::string("must be positive, got ") + format_number(params.r_in));
  }
  if (!(params.r_out > params.r_in) || !std::isfinite(params.r_out)) {
    throw ParameterError("r_out", std::string("must exceed r_in = ") + format_number(params.r_in) + ", got " +
                                      format_number(params.r_out));
  }
  if (!(params.sample_spacing > 0.0) || !(params.sample_spacing <= params.r_out - params.r_in)) {
    throw ParameterError("sample_spacing", std::string("must lie in (0, r_out - r_in], got ") + format_number(params.sample_spacing));
  }
  const double bins = (params.r_out - params.r_in) / params.sample_spacing;
  if (std::abs(bins - std::round(bins)) > 1e-9 * bins) {
    throw ParameterError("sample_spacing", std::string("must divide the gap r_out - r_in = ") +
                                               format_number(params.r_out - params.r_in) + ", got " +
                                               format_number(params.sample_spacing));
  }
  const double overlap = std::isnan(params.overlap) ? params.Ls / 2.0 : params.overlap;
  if (!(overlap >= 0.0 && 2.0 * overlap < params.r_out - params.r_in)) {
    throw ParameterError("overlap", std::string("must lie in [0, (r_out - r_in)/2) = [0, ") +
                                        format_number(0.5 * (params.r_out - params.r_in)) + "), got " +
                                        format_number(overlap));
  }
  InfluenceFunction::from_options(params.influence, params.Ls);  // throws on a bad sw, cutoff or diameter
  const bool default_window = std::isnan(params.fit_window.lo) && std::isnan(params.fit_window.hi);
  const FitWindow window = default_window ? default_couette_fit_window(params.r_in, params.r_out) : params.fit_window;
  const std::string text = std::string("[") + format_number(window.lo) + ", " + format_number(window.hi) + "]";
  if (!(window.lo < window.hi)) {
    throw ParameterError("fit_window", std::string("needs lo < hi, got ") + text +
                                           (default_window ? " (the default rule; give a window explicitly)" : ""));
  }
  if (!(window.lo >= params.r_in && window.hi <= params.r_out)) {
    throw ParameterError("fit_window", text + " lies outside the gap [" + format_number(params.r_in) + ", " +
                                           format_number(params.r_out) + "]");
  }
  if (!(window.hi - window.lo >= 2.0 * params.sample_spacing)) {
    throw ParameterError("fit_window", text + " holds fewer than two bin centres at spacing " +
                                           format_number(params.sample_spacing));
  }
}

CouetteParams resolve(const CouetteParams& params) {
  validate(params);
  CouetteParams out = params;
  if (std::isnan(out.overlap)) out.overlap = out.Ls / 2.0;
  if (out.influence.kind == InfluenceKind::gaussian && std::isnan(out.influence.sw)) out.influence.sw = out.Ls / 4.0;
  if (out.influence.kind == InfluenceKind::disc && std::isnan(out.influence.disc_diameter)) {
    out.influence.disc_diameter = out.Ls;
  }
  if (std::isnan(out.fit_window.lo) && std::isnan(out.fit_window.hi)) {
    out.fit_window = default_couette_fit_window(out.r_in, out.r_out);
  }
  return out;
}

CouettePrediction couette_prediction(const CouetteParams& params) {
  const CouetteParams resolved = resolve(params);
  return couette_prediction(resolved, bin_centres(resolved.r_in, resolved.r_out, resolved.sample_spacing));
}

CouettePrediction couette_prediction(const CouetteParams& input, const std::vector<double>& r) {
  CouettePrediction out;
  out.params = resolve(input);
  const CouetteParams& p = out.params;
  for (double position : r) {
    if (!(position >= p.r_in && position <= p.r_out)) {
      throw ParameterError("positions", std::string("every sample must lie in the gap [") + format_number(p.r_in) +
                                            ", " + format_number(p.r_out) + "], got " + format_number(position));
    }
  }
  const CouetteStress stress(p.phi_deg * degree, p.r_in);
  const CouetteSpotDensity density(stress, p.r_out, {p.Ls, p.dt}, p.drift);
  const InfluenceFunction influence = InfluenceFunction::from_options(p.influence, p.Ls);

  out.raw_linear = make_profile(r, "v_theta/v_w");
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double psi = density.psi_star(r[i]);
    out.psi_star.push_back(psi);
    out.pressure.push_back(stress.pressure_at_angle(psi));
    out.tilt_deg.push_back(density.tilt(r[i]) / degree);
    out.raw_linear.value[i] = density.velocity(r[i]);
  }
  out.raw_angular = to_angular(out.raw_linear, p.r_in);
  out.raw_angular.quantity = std::string("omega/omega_w");
  out.raw_fit_linear = fit_half_width(out.raw_linear, p.fit_window, FitQuantity::linear);
  out.raw_fit_angular = fit_half_width(out.raw_linear, p.fit_window, FitQuantity::angular);

  for (WallHypothesis hypothesis : {WallHypothesis::H1, WallHypothesis::H2}) {
    const CouetteWallModel model(density, p.r_out, hypothesis, p.overlap);
    CouetteWallResult result;
    result.hypothesis = hypothesis;
    result.continuity_constant = model.continuity_constant();
    result.linear = make_profile(r, "v_theta/v_w");
    for (std::size_t i = 0; i < r.size(); ++i) result.linear.value[i] = model.smoothed(influence, r[i]);
    result.angular = to_angular(result.linear, p.r_in);
    result.angular.quantity = std::string("omega/omega_w");
    result.fit_linear = fit_half_width(result.linear, p.fit_window, FitQuantity::linear);
    result.fit_angular = fit_half_width(result.linear, p.fit_window, FitQuantity::angular);
    (hypothesis == WallHypothesis::H1 ? out.h1 : out.h2) = std::move(result);
  }
  return out;
}

}  // namespace sfr
