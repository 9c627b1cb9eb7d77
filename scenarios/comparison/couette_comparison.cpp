#include "scenarios/comparison/couette_comparison.hpp"

#include "io/csv_table.hpp"
#include "scenarios/comparison/sfr_settings.hpp"
#include "scenarios/comparison/uncertainty_json.hpp"
#include "sfr/couette_prediction.hpp"
#include "sfr/parse_option.hpp"
#include "sfr/profile_fits.hpp"

#include <cmath>
#include <filesystem>

namespace sfrdem::scenarios {

namespace {

sfr::HalfWidthFit fit_or_nan(const sfr::Profile& p, sfr::FitWindow w, sfr::FitQuantity q) {
  try {
    return sfr::fit_half_width(p, w, q, sfr::FitQuantity::linear);
  } catch (const std::exception&) {
    sfr::HalfWidthFit none;
    none.half_width = NAN;
    return none;
  }
}

// Root-mean-square of ln(v_dem / v_sfr) over the window's bins where the DEM saw flow; and the same
// after removing the mean offset (which a wall-velocity constant or a normalisation would shift).
std::pair<double, double> log_errors(const sfr::Profile& dem, const sfr::Profile& sfr_profile, sfr::FitWindow w) {
  std::vector<double> d;
  for (std::size_t k = 0; k < dem.size(); ++k)
    if (w.contains(dem.position[k]) && dem.value[k] > 0.0 && sfr_profile.value[k] > 0.0)
      d.push_back(std::log(dem.value[k] / sfr_profile.value[k]));
  if (d.empty()) return {NAN, NAN};
  double mean = 0, sq = 0;
  for (double x : d) mean += x, sq += x * x;
  mean /= static_cast<double>(d.size());
  double shape = 0;
  for (double x : d) shape += (x - mean) * (x - mean);
  return {std::sqrt(sq / d.size()), std::sqrt(shape / d.size())};
}

}  // namespace

double half_width_or_nan(const sfr::Profile& linear, double fit_lo, double fit_hi, sfr::FitQuantity quantity) {
  return fit_or_nan(linear, {fit_lo, fit_hi}, quantity).half_width;
}

double near_wall_velocity(const sfr::Profile& linear, double r_in) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < linear.size(); ++k)
    if (linear.position[k] < r_in + 2.0 && (linear.samples.empty() || linear.samples[k] > 0)) sum += linear.value[k], ++n;
  return n ? sum / n : NAN;
}

double flat_stretch(const sfr::Profile& linear, double fit_lo, double fit_hi) {
  const auto fit = fit_or_nan(linear, {fit_lo, fit_hi}, sfr::FitQuantity::linear);
  if (!std::isfinite(fit.half_width) || linear.size() == 0 || !(linear.value[0] > 0.0)) return NAN;
  // ln v = a - (ln 2) r / b meets ln v_first at r*; the stretch is r* - r_first, clipped at 0.
  const double r_star = (fit.intercept - std::log(linear.value[0])) * fit.half_width / std::log(2.0);
  return std::max(0.0, r_star - linear.position[0]);
}

nlohmann::json compare_couette(const io::Config& c, const CouetteMeasurement& dem, const std::string& dir) {
  sfr::CouetteParams params;
  params.r_in = dem.r_in;
  params.r_out = dem.r_out;
  params.phi_deg = c.number("sfr.phi");
  params.Ls = c.number("sfr.Ls");
  params.drift = drift_options(c);
  params.influence = influence_options(c);
  params.fit_window = {dem.fit_lo, dem.fit_hi};
  params.fit_quantity = sfr::parse_option<sfr::FitQuantity>(c.text("sfr.fit_quantity"));
  params.wall = sfr::parse_option<sfr::WallHypothesis>(c.text("sfr.wall"));
  params.sample_spacing = dem.linear.size() > 1 ? dem.linear.position[1] - dem.linear.position[0] : 0.5;
  const sfr::CouettePrediction prediction = sfr::couette_prediction(params, dem.linear.position);

  const sfr::FitWindow window{dem.fit_lo, dem.fit_hi};
  nlohmann::json out;
  out["fit_window"] = {dem.fit_lo, dem.fit_hi};
  out["fitted_quantity"] = c.text("sfr.fit_quantity");
  out["sfr_options"] = sfr_options_json(c);
  nlohmann::json dem_b, sfr_b;
  for (const auto q : {sfr::FitQuantity::linear, sfr::FitQuantity::angular}) {
    const std::string name = q == sfr::FitQuantity::linear ? "linear" : "angular";
    const auto e = measure::profile_quantity_error(dem.blocks, dem.linear_without, [&](const sfr::Profile& p) {
      return half_width_or_nan(p, dem.fit_lo, dem.fit_hi, q);
    });
    const auto pooled = fit_or_nan(dem.linear, window, q);
    dem_b[name] = {{"half_width", pooled.half_width}, {"residual_rms", pooled.residual_rms}, {"points", pooled.points}};
    put_uncertainty(dem_b[name], "uncertainty", e);
    sfr_b[name] = {{"H1", prediction.h1.fit(q).half_width},
                   {"H2", prediction.h2.fit(q).half_width},
                   {"raw", q == sfr::FitQuantity::linear ? prediction.raw_fit_linear.half_width
                                                          : prediction.raw_fit_angular.half_width}};
  }
  out["dem"]["half_width"] = dem_b;
  out["sfr"]["half_width"] = sfr_b;
  out["half_width_dem"] = dem_b[c.text("sfr.fit_quantity")]["half_width"];
  out["half_width_dem_uncertainty"] = dem_b[c.text("sfr.fit_quantity")]["uncertainty"];
  out["half_width_dem_uncertainty_plateau"] = dem_b[c.text("sfr.fit_quantity")]["uncertainty_plateau"];
  out["half_width_sfr"] = prediction.half_width();
  for (const auto* wall : {&prediction.h1, &prediction.h2}) {
    const std::string name = wall == &prediction.h1 ? "H1" : "H2";
    const auto [error, shape] = log_errors(dem.linear, wall->linear, window);
    out["log_profile_error"][name] = error;
    out["log_shape_error"][name] = shape;
    out["sfr"]["flat_stretch"][name] = flat_stretch(wall->linear, dem.fit_lo, dem.fit_hi);
  }
  out["dem"]["flat_stretch"] = flat_stretch(dem.linear, dem.fit_lo, dem.fit_hi);
  const auto near_wall = measure::profile_quantity_error(
      dem.blocks, dem.linear_without, [&](const sfr::Profile& p) { return near_wall_velocity(p, dem.r_in); });
  out["dem"]["near_wall_velocity"] = {{"value", near_wall.value}};
  put_uncertainty(out["dem"]["near_wall_velocity"], "uncertainty", near_wall);

  io::CsvTable table({"r", "dem_v", "dem_v_uncertainty", "dem_samples", "sfr_H1_v", "sfr_H2_v", "sfr_raw_v",
                      "dem_omega", "sfr_H1_omega", "sfr_H2_omega"});
  for (std::size_t k = 0; k < dem.linear.size(); ++k) {
    const double r = dem.linear.position[k];
    const double to_omega = dem.r_in / r;
    table.add_row({r, dem.linear.value[k], dem.linear.uncertainty.empty() ? NAN : dem.linear.uncertainty[k],
                   dem.linear.samples.empty() ? NAN : dem.linear.samples[k], prediction.h1.linear.value[k],
                   prediction.h2.linear.value[k], prediction.raw_linear.value[k], dem.linear.value[k] * to_omega,
                   prediction.h1.angular.value[k], prediction.h2.angular.value[k]});
  }
  table.write((std::filesystem::path(dir) / "comparison_profiles.csv").string());
  return out;
}

}  // namespace sfrdem::scenarios
