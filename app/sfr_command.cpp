// sfrdem sfr silo|couette: Stochastic Flow Rule predictions from the command line. Prints a short summary
// and, with --out DIR, writes the profiles (CSV and JSON) and a JSON summary with every option and the
// fitted widths.
#include "app/command.hpp"
#include "app/sfr_output.hpp"
#include "sfr/couette_prediction.hpp"
#include "sfr/parameter_error.hpp"
#include "sfr/parse_option.hpp"
#include "sfr/silo_prediction.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sfrdem::app {
namespace {

constexpr double not_given = std::numeric_limits<double>::quiet_NaN();

// Library parameter names -> the options that set them, so that errors name what the user typed.
const std::map<std::string, std::string>& option_names() {
  static const std::map<std::string, std::string> names{
      {"phi_deg", "--phi"},          {"Ls", "--Ls"},
      {"dt", "--dt"},                {"r_in", "--rin"},
      {"r_out", "--rout"},           {"fit_window", "--fit-window"},
      {"fit_quantity", "--fit-quantity"}, {"wall", "--wall"},
      {"sw", "--sw"},                {"cutoff", "--sw-cutoff"},
      {"disc_diameter", "--disc-diameter"}, {"influence", "--influence"},
      {"overlap", "--overlap"},      {"sample_spacing", "--dr"},
      {"drift_rule", "--drift-rule"}, {"imbalance_force", "--imbalance-force"},
      {"equation", "--equation"},    {"orifice_half_width", "--half-width-orifice"},
      {"wall_half_width", "--walls"}, {"heights", "--heights"},
      {"x_bin", "--x-bin"},          {"free_surface_height", "--free-surface"},
  };
  return names;
}

[[noreturn]] void rethrow_for_command_line(const sfr::ParameterError& error) {
  const auto found = option_names().find(error.parameter());
  const std::string option = found == option_names().end() ? error.parameter() : found->second;
  throw std::invalid_argument(option + ": " + error.reason());
}

// Options shared by both geometries.
struct ModelArguments {
  double phi_deg = 25.0;
  double Ls = 4.0;
  std::string drift_rule = "slip_projection";
  std::string imbalance_force = "deviatoric";
  std::string influence = "gaussian";
  double sw = not_given;
  double cutoff = std::numeric_limits<double>::infinity();
  double disc_diameter = not_given;
  std::string out;
};

void add_model_options(CLI::App& command, ModelArguments& a) {
  command.add_option("--phi", a.phi_deg, "internal friction angle phi in degrees, in (0, 90)")->capture_default_str();
  command.add_option("--Ls", a.Ls, "spot size Ls in d (> 0); D2 = Ls^2/2dt, |D1| = Ls/dt")->capture_default_str();
  command.add_option("--drift-rule", a.drift_rule,
                     "drift direction rule: " + sfr::allowed_values<sfr::DriftRule>() + " (provisional, docs/physics/sfr.md S1)")
      ->capture_default_str();
  command.add_option("--imbalance-force", a.imbalance_force,
                     "spot imbalance force: " + sfr::allowed_values<sfr::ImbalanceForce>() +
                         " (F ~ f - grad p, or f - cos^2(phi) grad p)")
      ->capture_default_str();
  command.add_option("--influence", a.influence,
                     "influence function: " + sfr::allowed_values<sfr::InfluenceKind>() +
                         " (normalised Gaussian, optionally truncated by --sw-cutoff, or uniform disc)")
      ->capture_default_str();
  command.add_option("--sw", a.sw, "Gaussian influence width (standard deviation) in d, > 0 (default Ls/4)");
  command.add_option("--sw-cutoff", a.cutoff,
                     "Gaussian truncation radius in units of sw, > 0; the truncated kernel is renormalised "
                     "(default inf: the exact Gaussian)");
  command.add_option("--disc-diameter", a.disc_diameter, "disc influence diameter in d, > 0 (default Ls)");
  command.add_option("--out", a.out, "folder for the CSV and JSON results (created; files replaced atomically)");
}

sfr::DriftOptions drift_options(const ModelArguments& a) {
  sfr::DriftOptions options;
  options.rule = sfr::parse_option<sfr::DriftRule>(a.drift_rule);
  options.imbalance_force = sfr::parse_option<sfr::ImbalanceForce>(a.imbalance_force);
  return options;
}

sfr::InfluenceOptions influence_options(const ModelArguments& a) {
  sfr::InfluenceOptions options;
  options.kind = sfr::parse_option<sfr::InfluenceKind>(a.influence);
  options.sw = a.sw;
  options.cutoff = a.cutoff;
  options.disc_diameter = a.disc_diameter;
  return options;
}

std::string fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

std::string describe_influence(const sfr::InfluenceOptions& o) {
  if (o.kind == sfr::InfluenceKind::disc) return std::string("disc of diameter ") + fixed(o.disc_diameter, 3) + " d";
  return std::string("Gaussian sw = ") + fixed(o.sw, 3) + " d" +
         (std::isfinite(o.cutoff) ? std::string(", truncated at ") + fixed(o.cutoff, 2) + " sw" : std::string());
}

// --- couette -------------------------------------------------------------------------------------------

struct CouetteArguments {
  ModelArguments model;
  double r_in = 40.0;
  double r_out = 60.0;
  std::string wall = "H1";
  std::vector<double> fit_window;
  std::string fit_quantity = "linear";
  double overlap = not_given;
  double spacing = 0.5;
};

sfr::CouetteParams couette_params(const CouetteArguments& a) {
  sfr::CouetteParams p;
  p.r_in = a.r_in;
  p.r_out = a.r_out;
  p.phi_deg = a.model.phi_deg;
  p.Ls = a.model.Ls;
  p.drift = drift_options(a.model);
  p.influence = influence_options(a.model);
  p.overlap = a.overlap;
  p.sample_spacing = a.spacing;
  p.wall = sfr::parse_option<sfr::WallHypothesis>(a.wall);
  p.fit_quantity = sfr::parse_option<sfr::FitQuantity>(a.fit_quantity);
  if (!a.fit_window.empty()) {
    if (a.fit_window.size() != 2) {
      throw sfr::ParameterError("fit_window", std::string("needs two values LO,HI, got ") +
                                                  std::to_string(a.fit_window.size()));
    }
    p.fit_window = {a.fit_window[0], a.fit_window[1]};
  }
  return p;
}

void run_couette(const CouetteArguments& a) {
  sfr::CouettePrediction prediction;
  try {
    prediction = sfr::couette_prediction(couette_params(a));
  } catch (const sfr::ParameterError& error) {
    rethrow_for_command_line(error);
  }
  const sfr::CouetteParams& p = prediction.params;
  std::cout << "SFR annular Couette cell: r_in " << fixed(p.r_in, 2) << " d, r_out " << fixed(p.r_out, 2)
            << " d, phi " << fixed(p.phi_deg, 2) << " deg, Ls " << fixed(p.Ls, 3) << " d\n"
            << "  drift " << sfr::to_string(p.drift.rule) << " / " << sfr::to_string(p.drift.imbalance_force)
            << "; influence " << describe_influence(p.influence) << "; overlap R_o " << fixed(p.overlap, 3) << " d\n"
            << "  half-width b (d), fit of ln v over " << fixed(p.fit_window.lo, 2) << " < r < " << fixed(p.fit_window.hi, 2)
            << " d, at the centres of " << fixed(p.sample_spacing, 3) << " d bins:\n"
            << "                 linear   angular\n"
            << "    raw U        " << fixed(prediction.raw_fit_linear.half_width, 4) << "   "
            << fixed(prediction.raw_fit_angular.half_width, 4) << "\n"
            << "    H1           " << fixed(prediction.h1.fit_linear.half_width, 4) << "   "
            << fixed(prediction.h1.fit_angular.half_width, 4) << "\n"
            << "    H2           " << fixed(prediction.h2.fit_linear.half_width, 4) << "   "
            << fixed(prediction.h2.fit_angular.half_width, 4) << "\n"
            << "  half_width (" << sfr::to_string(p.wall) << ", " << sfr::to_string(p.fit_quantity)
            << ") = " << fixed(prediction.half_width(), 4) << " d\n";
  if (!a.model.out.empty()) {
    sfr_output::write_atomically(a.model.out, "couette_summary.json", sfr_output::couette_summary(prediction).dump(2) + "\n");
    sfr_output::write_atomically(a.model.out, "couette_profiles.json", sfr_output::couette_profiles(prediction).dump(1) + "\n");
    sfr_output::write_atomically(a.model.out, "couette_profiles.csv", sfr_output::couette_csv(prediction));
    std::cout << "  wrote couette_summary.json, couette_profiles.json, couette_profiles.csv in " << a.model.out << "\n";
  }
}

void add_couette(CLI::App& sfr) {
  auto args = std::make_shared<CouetteArguments>();
  auto* couette = sfr.add_subcommand(
      "couette", "annular Couette cell: stress, drift, raw velocity U(r), wall hypotheses H1 and H2, half-widths");
  add_model_options(*couette, args->model);
  couette->add_option("--rin", args->r_in, "inner (rotating, rough) wall radius in d, > 0")->capture_default_str();
  couette->add_option("--rout", args->r_out, "outer (fixed, rough) wall radius in d, > rin")->capture_default_str();
  couette->add_option("--wall", args->wall,
                      "wall hypothesis reported as half_width: H1|H2 (both are always computed and written)")
      ->capture_default_str();
  couette->add_option("--fit-window", args->fit_window,
                      "half-width fit window LO,HI in d, inside [rin, rout] (default: see below)")
      ->delimiter(',')
      ->expected(1, 2)
      ->type_name("LO,HI");
  couette->add_option("--fit-quantity", args->fit_quantity,
                      "velocity reported as half_width: linear (v_theta/v_w) | angular (omega/omega_w)")
      ->capture_default_str();
  couette->add_option("--overlap", args->overlap,
                      "distance R_o at which a spot overlaps a wall, in d, in [0, (rout-rin)/2) (default Ls/2)");
  couette->add_option("--dr", args->spacing,
                      "profile bin width in d, dividing rout - rin: samples at the bin centres rin + dr/2, "
                      "rin + 3dr/2, ... like the DEM's d/2 bins; the fits use them")
      ->capture_default_str();
  couette->footer(
      "Default fit window: rin + 5 < r < min(rin + 18, rout - 2) (d). This is the thesis window 45 < r < 58 for "
      "rin = 40, rout = 60 and 35 < r < 48 for rin = 30, rout = 50: it starts past the flattened region next to "
      "the rotating wall and keeps to the 13 d beyond it where the DEM velocity is still measurable.\n"
      "Velocities are normalised by the inner wall speed v_w; the stress by p(rin) = 1.");
  couette->callback([args] { run_couette(*args); });
}

// --- silo ----------------------------------------------------------------------------------------------

struct SiloArguments {
  ModelArguments model;
  double orifice_half_width = 3.0;
  double wall_half_width = 75.0;
  std::vector<double> heights{10.0, 30.0};
  std::string equation = "full";
  double x_bin = 1.0;
  double free_surface = 62.2;
};

void run_silo(const SiloArguments& a) {
  sfr::SiloPrediction prediction;
  try {
    sfr::SiloParams p;
    p.phi_deg = a.model.phi_deg;
    p.Ls = a.model.Ls;
    p.orifice_half_width = a.orifice_half_width;
    p.wall_half_width = a.wall_half_width;
    p.free_surface_height = a.free_surface;
    p.heights = a.heights;
    p.x_bin = a.x_bin;
    p.equation = sfr::parse_option<sfr::SiloEquation>(a.equation);
    p.drift = drift_options(a.model);
    p.influence = influence_options(a.model);
    prediction = sfr::silo_prediction(p);
  } catch (const sfr::ParameterError& error) {
    rethrow_for_command_line(error);
  }
  const sfr::SiloParams& p = prediction.params;
  std::cout << "SFR wide silo: orifice |x| < " << fixed(p.orifice_half_width, 2) << " d, walls at +-"
            << fixed(p.wall_half_width, 2) << " d, phi " << fixed(p.phi_deg, 2) << " deg, Ls " << fixed(p.Ls, 3)
            << " d, " << sfr::to_string(p.equation) << " equation\n"
            << "  drift " << sfr::to_string(p.drift.rule) << " / " << sfr::to_string(p.drift.imbalance_force)
            << " -> (" << fixed(prediction.drift_direction.x(), 3) << ", " << fixed(prediction.drift_direction.y(), 3)
            << "); influence " << describe_influence(p.influence) << "\n"
            << "  z (d)   W^2 raw    W^2 smoothed   W^2 from " << fixed(p.x_bin, 2) << " d bins   Gaussian fit var\n";
  for (const auto& h : prediction.heights) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-7.2f %-10.4f %-14.4f %-19.4f %.4f\n", h.z, h.width2_raw, h.width2,
                  h.binned.width2, h.gaussian.variance);
    std::cout << line;
  }
  if (prediction.width2_line) {
    std::cout << "  W^2(z) = " << fixed(prediction.width2_line->intercept, 4) << " + "
              << fixed(prediction.width2_line->slope, 4) << " z   (theory " << fixed(prediction.width2_intercept_theory, 4)
              << " + " << fixed(prediction.width2_slope_theory, 4) << " z)\n";
  }
  if (!a.model.out.empty()) {
    sfr_output::write_atomically(a.model.out, "silo_summary.json", sfr_output::silo_summary(prediction).dump(2) + "\n");
    sfr_output::write_atomically(a.model.out, "silo_profiles.json", sfr_output::silo_profiles(prediction).dump(1) + "\n");
    sfr_output::write_atomically(a.model.out, "silo_profiles.csv", sfr_output::silo_csv(prediction));
    std::cout << "  wrote silo_summary.json, silo_profiles.json, silo_profiles.csv in " << a.model.out << "\n";
  }
}

void add_silo(CLI::App& sfr) {
  auto args = std::make_shared<SiloArguments>();
  auto* silo = sfr.add_subcommand(
      "silo", "wide flat-bottomed silo: downward velocity profiles at given heights and W^2 against height");
  add_model_options(*silo, args->model);
  silo->add_option("--half-width-orifice", args->orifice_half_width,
                   "orifice half-width a in d, in [0, walls); 0 is a point orifice")
      ->capture_default_str();
  silo->add_option("--walls", args->wall_half_width, "half width L of the silo in d: reflecting walls at x = +-L")
      ->capture_default_str();
  silo->add_option("--heights", args->heights, "comma-separated heights z above the floor in d, each in (0, free surface]")
      ->delimiter(',')
      ->type_name("Z1,Z2,...")
      ->capture_default_str();
  silo->add_option("--equation", args->equation,
                   "spot density equation: full (elliptic) | parabolic (kinematic model, d_zz dropped)")
      ->capture_default_str();
  silo->add_option("--x-bin", args->x_bin, "profile bin width in d; must divide 2L")->capture_default_str();
  silo->add_option("--free-surface", args->free_surface, "free-surface height z_s of the stress field in d")
      ->capture_default_str();
  silo->footer(
      "Profiles are bin means of the downward velocity per unit discharge, v/Q (1/d), with Q the flux through a "
      "horizontal section. W^2 = Integral x^2 v dx / Q is given exactly (raw and smoothed) and as estimated from "
      "the bins, as a DEM probe would.");
  silo->callback([args] { run_silo(*args); });
}

const CommandRegistration registration{"sfr", [](CLI::App& program) {
  auto* sfr = program.add_subcommand("sfr", "Stochastic Flow Rule predictions (continuum, no particles)");
  sfr->require_subcommand(1);
  add_couette(*sfr);
  add_silo(*sfr);
}};

}  // namespace
}  // namespace sfrdem::app
