#include "scenarios/comparison/silo_comparison.hpp"

#include "io/csv_table.hpp"
#include "measure/profile_uncertainty.hpp"
#include "scenarios/comparison/sfr_settings.hpp"
#include "scenarios/comparison/uncertainty_json.hpp"
#include "sfr/parse_option.hpp"
#include "sfr/profile_fits.hpp"
#include "sfr/silo_prediction.hpp"

#include <cmath>
#include <filesystem>
#include <functional>

namespace sfrdem::scenarios {

namespace {

// The profile divided by its flux sum(v) dx, so that DEM (particles per tau) and SFR (per unit flux)
// compare in shape.
sfr::Profile unit_flux(sfr::Profile p) {
  double total = 0.0;
  const double dx = p.size() > 1 ? p.position[1] - p.position[0] : 1.0;
  for (double v : p.value) total += v * dx;
  if (total > 0.0) {
    for (double& v : p.value) v /= total;
    for (double& u : p.uncertainty) u /= total;
  }
  return p;
}

template <class Fit>
double or_nan(Fit fit) {
  try {
    return fit();
  } catch (const std::exception&) {
    return NAN;
  }
}

// The SFR's silo from the comparison's settings and the measured cell: its width, orifice, free
// surface (the bed, or a diameter above the highest measured height) and the DEM's heights and bins.
sfr::SiloParams silo_params(const io::Config& c, const SiloMeasurement& dem) {
  sfr::SiloParams params;
  params.phi_deg = c.number("sfr.phi");
  params.Ls = c.number("sfr.Ls");
  params.drift = drift_options(c);
  params.influence = influence_options(c);
  params.orifice_half_width = dem.orifice_half_width;
  params.wall_half_width = dem.half_width;
  params.free_surface_height = std::max(dem.bed_height, *std::max_element(dem.heights.begin(), dem.heights.end()) + 1.0);
  params.heights = dem.heights;
  params.x_bin = dem.profiles.empty() || dem.profiles[0].size() < 2 ? 1.0
                                                                      : dem.profiles[0].position[1] - dem.profiles[0].position[0];
  params.equation = sfr::parse_option<sfr::SiloEquation>(c.text("sfr.equation"));
  return params;
}

using WidthOf = std::function<double(const sfr::Profile&)>;

struct HeightComparison {
  nlohmann::json row;  // of comparison.json's "heights"
  double width2_dem = NAN;
};

// The comparison at the h-th height: W^2 and the Gaussian variance of the DEM (blocked-jackknife
// errors) and of the SFR, and the shape error; the profiles side by side go into `table`.
HeightComparison compare_height(const SiloMeasurement& dem, const sfr::SiloPrediction& prediction, std::size_t h,
                              sfr::FitWindow across, const WidthOf& w2_of, io::CsvTable& table) {
  const double z = dem.heights[h];
  const sfr::Profile d = unit_flux(dem.profiles[h]);
  const sfr::Profile& s = prediction.heights[h].smoothed;
  const sfr::Profile& s_raw = prediction.heights[h].raw;
  // Shape error: root-mean-square difference of the unit-flux profiles, relative to the SFR peak.
  double peak = 0.0, sq = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < std::min(d.size(), s.size()); ++k) {
    peak = std::max(peak, s.value[k]);
    sq += (d.value[k] - s.value[k]) * (d.value[k] - s.value[k]);
    ++n;
    table.add_row({z, d.position[k], d.value[k], d.uncertainty.empty() ? NAN : d.uncertainty[k],
                   d.samples.empty() ? NAN : d.samples[k], s.value[k], s_raw.value[k]});
  }
  const auto without = [&](int first, int last) { return dem.profile_without(h, first, last); };
  const auto w2 = measure::profile_quantity_error(dem.blocks, without, w2_of);
  const auto gauss = measure::profile_quantity_error(dem.blocks, without, [&](const sfr::Profile& p) {
    return or_nan([&] { return sfr::fit_gaussian(unit_flux(p), across, 0.0).variance; });
  });
  nlohmann::json row = {{"z", z},
                        {"width2_dem", w2.value},
                        {"width2_sfr", prediction.heights[h].binned.width2},
                        {"gaussian_variance_dem", gauss.value},
                        {"gaussian_variance_sfr", prediction.heights[h].gaussian.variance},
                        {"profile_error", n ? std::sqrt(sq / n) / peak : NAN}};
  put_uncertainty(row, "width2_dem_uncertainty", w2);
  put_uncertainty(row, "gaussian_variance_dem_uncertainty", gauss);
  return {row, w2.value};
}

// The DEM's line W^2 = slope z + intercept through the heights `line_heights`, its errors by the
// blocked jackknife with every height's profile pooled without the same blocks.
nlohmann::json dem_width2_line(const SiloMeasurement& dem, const std::vector<std::size_t>& line_heights,
                               const WidthOf& w2_of) {
  const auto line_without = [&](int first, int last) {
    std::vector<double> z, w2;
    for (const std::size_t h : line_heights) {
      z.push_back(dem.heights[h]);
      w2.push_back(w2_of(dem.profile_without(h, first, last)));
      if (!std::isfinite(w2.back())) return sfr::LineFit{NAN, NAN, NAN, 0};
    }
    return sfr::fit_line(z, w2);
  };
  const auto line_error = [&](double sfr::LineFit::*part) {
    if (dem.blocks >= 2) return measure::blocked_jackknife(dem.blocks, [&](int f, int l) { return line_without(f, l).*part; });
    measure::BlockedError alone;
    alone.value = line_without(0, 0).*part;
    alone.standard_error = NAN;
    return alone;
  };
  const auto slope = line_error(&sfr::LineFit::slope), intercept = line_error(&sfr::LineFit::intercept);
  nlohmann::json line = {{"width2_slope", slope.value}, {"width2_intercept", intercept.value}};
  put_uncertainty(line, "width2_slope_uncertainty", slope);
  put_uncertainty(line, "width2_intercept_uncertainty", intercept);
  return line;
}

}  // namespace

nlohmann::json compare_silo(const io::Config& c, const SiloMeasurement& dem, const std::string& dir) {
  const sfr::SiloPrediction prediction = sfr::silo_prediction(silo_params(c, dem));
  const sfr::FitWindow across{-dem.half_width, dem.half_width};
  const WidthOf w2_of = [&](const sfr::Profile& p) {
    return or_nan([&] { return sfr::mean_square_width(p, across, 0.0).width2; });
  };
  nlohmann::json out;
  out["sfr_options"] = sfr_options_json(c);
  out["heights"] = nlohmann::json::array();
  io::CsvTable table({"z", "x", "dem_v", "dem_v_uncertainty", "dem_samples", "sfr_v", "sfr_v_raw"});
  std::vector<double> z_sfr, w2_sfr;
  std::vector<std::size_t> line_heights;  // the heights of the DEM's W^2 line
  for (std::size_t h = 0; h < dem.heights.size(); ++h) {
    const HeightComparison height = compare_height(dem, prediction, h, across, w2_of, table);
    out["heights"].push_back(height.row);
    if (std::isfinite(height.width2_dem) && dem.in_width_line[h]) line_heights.push_back(h);
    z_sfr.push_back(dem.heights[h]);
    w2_sfr.push_back(prediction.heights[h].binned.width2);
  }
  table.write((std::filesystem::path(dir) / "comparison_profiles.csv").string());
  if (line_heights.size() >= 2) out["dem"] = dem_width2_line(dem, line_heights, w2_of);
  const auto sfr_line = sfr::fit_line(z_sfr, w2_sfr);
  out["sfr"] = {{"width2_slope", sfr_line.slope},
                {"width2_intercept", sfr_line.intercept},
                {"width2_slope_theory", prediction.width2_slope_theory},
                {"width2_intercept_theory", prediction.width2_intercept_theory}};
  return out;
}

}  // namespace sfrdem::scenarios
