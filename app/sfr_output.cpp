#include "app/sfr_output.hpp"
#include "app/git_revision.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace sfrdem::app::sfr_output {

namespace {

// JSON has no NaN or infinity; they are written as null.
nlohmann::ordered_json number(double value) { return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(); }

std::string csv_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

nlohmann::ordered_json build_info() {
  return {{"program", "sfrdem"}, {"version", SFRDEM_VERSION}, {"git_revision", sfrdem::app::git_revision()}};
}

}  // namespace

nlohmann::ordered_json to_json(const sfr::Profile& profile) {
  nlohmann::ordered_json out{{"coordinate", profile.coordinate},
                     {"quantity", profile.quantity},
                     {"position", profile.position},
                     {"value", profile.value}};
  if (!profile.uncertainty.empty()) out["uncertainty"] = profile.uncertainty;
  if (!profile.samples.empty()) out["samples"] = profile.samples;
  return out;
}

nlohmann::ordered_json to_json(const sfr::HalfWidthFit& fit) {
  return {{"half_width", number(fit.half_width)},
          {"intercept", number(fit.intercept)},
          {"slope", number(fit.slope)},
          {"window", {fit.window.lo, fit.window.hi}},
          {"points", fit.points},
          {"skipped", fit.skipped},
          {"residual_rms", number(fit.residual_rms)},
          {"quantity", sfr::to_string(fit.quantity)}};
}

nlohmann::ordered_json to_json(const sfr::LineFit& fit) {
  return {{"slope", number(fit.slope)},
          {"intercept", number(fit.intercept)},
          {"residual_rms", number(fit.residual_rms)},
          {"points", fit.points}};
}

nlohmann::ordered_json to_json(const sfr::MeanSquareWidth& width) {
  return {{"width2", number(width.width2)},
          {"centre", number(width.centre)},
          {"total", number(width.total)},
          {"window", {width.window.lo, width.window.hi}},
          {"points", width.points}};
}

nlohmann::ordered_json to_json(const sfr::GaussianFit& fit) {
  return {{"variance", number(fit.variance)},
          {"centre", number(fit.centre)},
          {"amplitude", number(fit.amplitude)},
          {"window", {fit.window.lo, fit.window.hi}},
          {"points", fit.points},
          {"residual_rms", number(fit.residual_rms)},
          {"converged", fit.converged}};
}

nlohmann::ordered_json to_json(const sfr::DriftOptions& options) {
  return {{"drift_rule", sfr::to_string(options.rule)},
          {"imbalance_force", sfr::to_string(options.imbalance_force)},
          {"undefined_tolerance", options.undefined_tolerance}};
}

nlohmann::ordered_json to_json(const sfr::InfluenceOptions& options) {
  nlohmann::ordered_json out{{"influence", sfr::to_string(options.kind)}};
  if (options.kind == sfr::InfluenceKind::gaussian) {
    out["sw"] = number(options.sw);
    out["cutoff"] = std::isfinite(options.cutoff) ? nlohmann::ordered_json(options.cutoff) : nlohmann::ordered_json("inf");
  } else {
    out["disc_diameter"] = number(options.disc_diameter);
  }
  return out;
}

nlohmann::ordered_json couette_summary(const sfr::CouettePrediction& prediction) {
  const sfr::CouetteParams& p = prediction.params;
  const sfr::CouetteWallResult& chosen = prediction.chosen();
  nlohmann::ordered_json options{{"r_in", p.r_in},
                         {"r_out", p.r_out},
                         {"phi_deg", p.phi_deg},
                         {"Ls", p.Ls},
                         {"dt", p.dt},
                         {"drift", to_json(p.drift)},
                         {"influence", to_json(p.influence)},
                         {"overlap", p.overlap},
                         {"sample_spacing", p.sample_spacing},
                         {"fit_window", {p.fit_window.lo, p.fit_window.hi}},
                         {"fit_quantity", sfr::to_string(p.fit_quantity)},
                         {"wall", sfr::to_string(p.wall)}};
  // Flat copies of the options a reader looks for first.
  options["drift_rule"] = sfr::to_string(p.drift.rule);
  options["imbalance_force"] = sfr::to_string(p.drift.imbalance_force);
  const auto hypothesis = [](const sfr::CouetteWallResult& r) {
    return nlohmann::ordered_json{{"half_width_linear", number(r.fit_linear.half_width)},
                          {"half_width_angular", number(r.fit_angular.half_width)},
                          {"fit_linear", to_json(r.fit_linear)},
                          {"fit_angular", to_json(r.fit_angular)},
                          {"continuity_constant", number(r.continuity_constant)}};
  };
  return {{"geometry", "couette"},
          {"build", build_info()},
          {"options", options},
          {"wall_hypothesis", sfr::to_string(p.wall)},
          {"fit_quantity", sfr::to_string(p.fit_quantity)},
          {"fit_window", {p.fit_window.lo, p.fit_window.hi}},
          {"half_width", number(prediction.half_width())},
          {"half_width_linear", number(chosen.fit_linear.half_width)},
          {"half_width_angular", number(chosen.fit_angular.half_width)},
          {"raw", {{"half_width_linear", number(prediction.raw_fit_linear.half_width)},
                   {"half_width_angular", number(prediction.raw_fit_angular.half_width)},
                   {"fit_linear", to_json(prediction.raw_fit_linear)},
                   {"fit_angular", to_json(prediction.raw_fit_angular)}}},
          {"H1", hypothesis(prediction.h1)},
          {"H2", hypothesis(prediction.h2)}};
}

nlohmann::ordered_json couette_profiles(const sfr::CouettePrediction& prediction) {
  return {{"geometry", "couette"},
          {"build", build_info()},
          {"psi_star", prediction.psi_star},
          {"p_over_p_in", prediction.pressure},
          {"tilt_deg", prediction.tilt_deg},
          {"raw_linear", to_json(prediction.raw_linear)},
          {"raw_angular", to_json(prediction.raw_angular)},
          {"H1_linear", to_json(prediction.h1.linear)},
          {"H1_angular", to_json(prediction.h1.angular)},
          {"H2_linear", to_json(prediction.h2.linear)},
          {"H2_angular", to_json(prediction.h2.angular)}};
}

std::string couette_csv(const sfr::CouettePrediction& prediction) {
  std::string out =
      "r,psi_star,p_over_p_in,tilt_deg,raw_linear,raw_angular,H1_linear,H1_angular,H2_linear,H2_angular\n";
  for (std::size_t i = 0; i < prediction.raw_linear.size(); ++i) {
    out += csv_number(prediction.raw_linear.position[i]) + ',' + csv_number(prediction.psi_star[i]) + ',' +
           csv_number(prediction.pressure[i]) + ',' + csv_number(prediction.tilt_deg[i]) + ',' +
           csv_number(prediction.raw_linear.value[i]) + ',' + csv_number(prediction.raw_angular.value[i]) + ',' +
           csv_number(prediction.h1.linear.value[i]) + ',' + csv_number(prediction.h1.angular.value[i]) + ',' +
           csv_number(prediction.h2.linear.value[i]) + ',' + csv_number(prediction.h2.angular.value[i]) + '\n';
  }
  return out;
}

nlohmann::ordered_json silo_summary(const sfr::SiloPrediction& prediction) {
  const sfr::SiloParams& p = prediction.params;
  nlohmann::ordered_json options{{"phi_deg", p.phi_deg},
                         {"Ls", p.Ls},
                         {"dt", p.dt},
                         {"orifice_half_width", p.orifice_half_width},
                         {"wall_half_width", p.wall_half_width},
                         {"free_surface_height", p.free_surface_height},
                         {"heights", p.heights},
                         {"x_bin", p.x_bin},
                         {"equation", sfr::to_string(p.equation)},
                         {"drift", to_json(p.drift)},
                         {"influence", to_json(p.influence)}};
  options["drift_rule"] = sfr::to_string(p.drift.rule);
  options["imbalance_force"] = sfr::to_string(p.drift.imbalance_force);
  nlohmann::ordered_json heights = nlohmann::ordered_json::array();
  nlohmann::ordered_json widths = nlohmann::ordered_json::object();
  for (const auto& h : prediction.heights) {
    heights.push_back({{"z", h.z},
                       {"width2", number(h.width2)},
                       {"width2_raw", number(h.width2_raw)},
                       {"width2_binned", number(h.binned.width2)},
                       {"width2_binned_raw", number(h.binned_raw.width2)},
                       {"gaussian_variance", number(h.gaussian.variance)},
                       {"gaussian", to_json(h.gaussian)}});
    widths[csv_number(h.z)] = number(h.width2);
  }
  nlohmann::ordered_json out{{"geometry", "silo"},
                     {"build", build_info()},
                     {"options", options},
                     {"drift_direction", {prediction.drift_direction.x(), prediction.drift_direction.y()}},
                     {"width2_slope_theory", prediction.width2_slope_theory},
                     {"width2_intercept_theory", prediction.width2_intercept_theory},
                     {"width2_by_height", widths},
                     {"heights", heights}};
  const auto line = [&](const char* prefix, const std::optional<sfr::LineFit>& fit) {
    out[std::string(prefix) + "_slope"] = fit ? number(fit->slope) : nlohmann::ordered_json();
    out[std::string(prefix) + "_intercept"] = fit ? number(fit->intercept) : nlohmann::ordered_json();
  };
  line("width2", prediction.width2_line);
  line("width2_raw", prediction.width2_line_raw);
  line("width2_binned", prediction.width2_line_binned);
  return out;
}

nlohmann::ordered_json silo_profiles(const sfr::SiloPrediction& prediction) {
  nlohmann::ordered_json heights = nlohmann::ordered_json::array();
  for (const auto& h : prediction.heights) {
    heights.push_back({{"z", h.z}, {"raw", to_json(h.raw)}, {"smoothed", to_json(h.smoothed)}});
  }
  return {{"geometry", "silo"}, {"build", build_info()}, {"heights", heights}};
}

std::string silo_csv(const sfr::SiloPrediction& prediction) {
  std::string out = "z,x,v_raw,v_smoothed\n";
  for (const auto& h : prediction.heights) {
    for (std::size_t i = 0; i < h.raw.size(); ++i) {
      out += csv_number(h.z) + ',' + csv_number(h.raw.position[i]) + ',' + csv_number(h.raw.value[i]) + ',' +
             csv_number(h.smoothed.value[i]) + '\n';
    }
  }
  return out;
}

void write_atomically(const std::filesystem::path& folder, const std::string& name, const std::string& text) {
  std::filesystem::create_directories(folder);
  const std::filesystem::path target = folder / name;
  std::filesystem::path temporary = target;
  temporary += ".tmp";
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    if (!file) throw std::runtime_error(std::string("cannot write ") + temporary.string());
    file << text;
    file.flush();
    if (!file) throw std::runtime_error(std::string("failed writing ") + temporary.string());
  }
  std::filesystem::rename(temporary, target);
}

}  // namespace sfrdem::app::sfr_output
