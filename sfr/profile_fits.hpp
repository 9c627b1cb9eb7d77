#pragma once
// Reductions of a velocity profile (SFR or DEM) to the numbers the thesis compares (docs/physics/sfr.md §4.5, §5.8):
// the exponential half-width b, a Gaussian fit, the mean-square width, and a straight line (W^2 against
// height). Every fit returns the window it used, how many points entered, its residual and, for the
// half-width, which velocity it was fitted to.
#include "sfr/options.hpp"
#include "sfr/profile.hpp"

#include <optional>
#include <vector>

namespace sfr {

// Open interval of positions lo < x < hi in d, as the thesis writes its window "45 d < r < 58 d"; a
// sample within 1e-9 d of an end is left out. (For d/2 bins the centres never sit on the ends; for SFR
// samples at r_in + k/2 it matters under H1, whose outer overlap layer starts exactly at 58 d.)
struct FitWindow {
  double lo = 0.0;
  double hi = 0.0;
  bool contains(double x) const { return x > lo + 1e-9 && x < hi - 1e-9; }
};

struct LineFit {
  double slope = 0.0;
  double intercept = 0.0;
  double residual_rms = 0.0;  // sqrt(mean squared residual)
  std::size_t points = 0;
};

// Ordinary least squares y = intercept + slope x (needs two distinct x).
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

struct HalfWidthFit {
  double half_width = 0.0;    // b: the velocity halves every b (d)
  double intercept = 0.0;     // a of ln v = a - (ln 2) r / b
  double slope = 0.0;         // -(ln 2)/b
  FitWindow window;
  std::size_t points = 0;     // points used
  std::size_t skipped = 0;    // points in the window dropped because v <= 0 (noise floor)
  double residual_rms = 0.0;  // of ln v
  FitQuantity quantity = FitQuantity::linear;
};

// Least squares of ln v = a - (ln 2) r / b over the window (docs/physics/sfr.md §5.8, docs/physics/dem.md §7 D10). `holds` says
// whether profile.value is the linear velocity v_theta or the angular velocity omega; `quantity` is what
// to fit; they are converted with the position r (normalisation only moves the intercept).
HalfWidthFit fit_half_width(const Profile& profile, FitWindow window, FitQuantity quantity,
                            FitQuantity holds = FitQuantity::linear);

struct GaussianFit {
  double amplitude = 0.0;
  double centre = 0.0;
  double variance = 0.0;
  FitWindow window;
  std::size_t points = 0;
  double residual_rms = 0.0;  // of v
  int iterations = 0;
  bool converged = false;
};

// Nonlinear least squares of v = A exp(-(x - x0)^2 / (2 var)) over the window (Levenberg-Marquardt from
// the moments), on v itself so that noisy zero tails carry no weight; x0 is held at fixed_centre if given.
GaussianFit fit_gaussian(const Profile& profile, FitWindow window, std::optional<double> fixed_centre = std::nullopt);

struct MeanSquareWidth {
  double width2 = 0.0;   // sum (x - c)^2 v / sum v
  double centre = 0.0;   // c: fixed, or the first moment
  double total = 0.0;    // sum v dx (the flux through the cross-section for a binned velocity)
  FitWindow window;
  std::size_t points = 0;
};

// The mean-square width of the points in the window: the bin-centred estimator a DEM profile gives,
// about the fixed centre if given and about the first moment otherwise. Uniform spacing is assumed for
// `total` (dx from the first two points).
MeanSquareWidth mean_square_width(const Profile& profile, FitWindow window,
                                  std::optional<double> fixed_centre = std::nullopt);

// A copy of a profile holding omega instead of v_theta (or back), value*scale/r resp. value*r/scale;
// with scale = r_in and a profile of v/v_w this gives omega/omega_w.
Profile to_angular(const Profile& linear, double scale);
Profile to_linear(const Profile& angular, double scale);

}  // namespace sfr
