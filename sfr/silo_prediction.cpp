#include "sfr/silo_prediction.hpp"

#include "sfr/parameter_error.hpp"
#include "sfr/silo_solution.hpp"
#include "sfr/silo_stress.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sfr {

namespace {

constexpr double degree = std::numbers::pi / 180.0;

std::size_t bin_count(const SiloParams& params) {
  return static_cast<std::size_t>(std::llround(2.0 * params.wall_half_width / params.x_bin));
}

}  // namespace

void validate(const SiloParams& params) {
  if (!(params.phi_deg > 0.0 && params.phi_deg < 90.0)) {
    throw ParameterError("phi_deg", std::string("must lie in (0, 90) degrees, got ") + format_number(params.phi_deg));
  }
  if (!(params.Ls > 0.0) || !std::isfinite(params.Ls)) {
    throw ParameterError("Ls", std::string("must be positive, got ") + format_number(params.Ls));
  }
  if (!(params.dt > 0.0) || !std::isfinite(params.dt)) {
    throw ParameterError("dt", std::string("must be positive, got ") + format_number(params.dt));
  }
  if (!(params.wall_half_width > 0.0) || !std::isfinite(params.wall_half_width)) {
    throw ParameterError("wall_half_width", std::string("must be positive, got ") + format_number(params.wall_half_width));
  }
  if (!(params.orifice_half_width >= 0.0 && params.orifice_half_width < params.wall_half_width)) {
    throw ParameterError("orifice_half_width", std::string("must lie in [0, L) = [0, ") +
                                                   format_number(params.wall_half_width) + "), got " +
                                                   format_number(params.orifice_half_width));
  }
  if (!(params.free_surface_height > 0.0) || !std::isfinite(params.free_surface_height)) {
    throw ParameterError("free_surface_height",
                         std::string("must be positive, got ") + format_number(params.free_surface_height));
  }
  if (params.heights.empty()) throw ParameterError("heights", "needs at least one height");
  for (double z : params.heights) {
    if (!(z > 0.0 && z <= params.free_surface_height)) {
      throw ParameterError("heights", std::string("each height must lie in (0, z_s] = (0, ") +
                                          format_number(params.free_surface_height) + "], got " + format_number(z));
    }
  }
  if (!(params.x_bin > 0.0) || !(params.x_bin <= 2.0 * params.wall_half_width)) {
    throw ParameterError("x_bin", std::string("must lie in (0, 2L], got ") + format_number(params.x_bin));
  }
  const double bins = 2.0 * params.wall_half_width / params.x_bin;
  if (std::abs(bins - std::round(bins)) > 1e-9 * bins) {
    throw ParameterError("x_bin", std::string("must divide the silo width 2L = ") +
                                      format_number(2.0 * params.wall_half_width) + ", got " + format_number(params.x_bin));
  }
  InfluenceFunction::from_options(params.influence, params.Ls);  // throws on a bad sw, cutoff or diameter
}

SiloParams resolve(const SiloParams& params) {
  validate(params);
  SiloParams out = params;
  if (out.influence.kind == InfluenceKind::gaussian && std::isnan(out.influence.sw)) out.influence.sw = out.Ls / 4.0;
  if (out.influence.kind == InfluenceKind::disc && std::isnan(out.influence.disc_diameter)) {
    out.influence.disc_diameter = out.Ls;
  }
  return out;
}

SiloPrediction silo_prediction(const SiloParams& input) {
  SiloPrediction out;
  out.params = resolve(input);
  const SiloParams& p = out.params;

  // The spectral solution assumes the uniform vertical drift of docs/physics/sfr.md §4.2; confirm that the chosen rule
  // gives it for this stress field (every rule of options.hpp does).
  const SiloStress stress(p.phi_deg * degree, p.free_surface_height);
  const DriftField drift(stress, {p.Ls, p.dt}, p.drift);
  for (double z : {0.0, 0.5 * p.free_surface_height, p.free_surface_height}) {
    const DriftDirection d = drift.direction({0.0, z});
    if (!d.defined || std::abs(d.direction.x()) > 1e-12 || d.direction.y() < 1.0 - 1e-12) {
      throw std::domain_error("silo_prediction: drift rule " + to_string(p.drift.rule) + " with imbalance force " +
                              to_string(p.drift.imbalance_force) +
                              " does not give the uniform upward drift the silo solution requires");
    }
  }
  out.drift_direction = drift.direction({0.0, 0.0}).direction;

  const SiloSpotSolution solution(p.wall_half_width, p.orifice_half_width, {p.Ls, p.dt}, p.equation);
  const InfluenceFunction influence = InfluenceFunction::from_options(p.influence, p.Ls);
  const std::size_t bins = bin_count(p);
  const FitWindow whole{-p.wall_half_width, p.wall_half_width};
  std::vector<double> edges(bins + 1);
  for (std::size_t i = 0; i <= bins; ++i) edges[i] = -p.wall_half_width + p.x_bin * static_cast<double>(i);
  edges.back() = p.wall_half_width;
  std::vector<double> z_values;
  std::vector<double> w2;
  std::vector<double> w2_raw;
  std::vector<double> w2_binned;
  for (double z : p.heights) {
    SiloHeightPrediction h;
    h.z = z;
    // Built, not assigned from literals: GCC 12 -O3 reports a false -Wrestrict on the latter.
    h.raw.coordinate = std::string(1, 'x');
    h.raw.quantity = std::string("v_down/Q");
    for (std::size_t i = 0; i < bins; ++i) h.raw.position.push_back(0.5 * (edges[i] + edges[i + 1]));
    h.raw.value = solution.bin_velocities(edges, z);
    h.smoothed = h.raw;
    h.smoothed.value = solution.bin_velocities(edges, z, &influence);
    h.width2_raw = solution.mean_square_width(z);
    h.width2 = solution.smoothed_mean_square_width(z, influence);
    h.binned_raw = mean_square_width(h.raw, whole, 0.0);
    h.binned = mean_square_width(h.smoothed, whole, 0.0);
    h.gaussian = fit_gaussian(h.smoothed, whole);
    z_values.push_back(z);
    w2.push_back(h.width2);
    w2_raw.push_back(h.width2_raw);
    w2_binned.push_back(h.binned.width2);
    out.heights.push_back(std::move(h));
  }
  bool distinct = false;
  for (double z : z_values) distinct = distinct || z != z_values.front();
  if (distinct) {
    out.width2_line = fit_line(z_values, w2);
    out.width2_line_raw = fit_line(z_values, w2_raw);
    out.width2_line_binned = fit_line(z_values, w2_binned);
  }
  out.width2_slope_theory = p.Ls;
  out.width2_intercept_theory = p.orifice_half_width * p.orifice_half_width / 3.0 + influence.x_variance();
  return out;
}

}  // namespace sfr
