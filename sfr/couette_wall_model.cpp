#include "sfr/couette_wall_model.hpp"

#include "sfr/parameter_error.hpp"

namespace sfr {

CouetteWallModel::CouetteWallModel(const CouetteSpotDensity& density, double r_out, WallHypothesis hypothesis,
                                   double overlap)
    : density_(&density), r_in_(density.inner_radius()), r_out_(r_out), hypothesis_(hypothesis) {
  if (!(r_out <= density.outer_limit() + 1e-12)) {
    throw ParameterError("r_out", std::string("beyond the range of the spot density (") + format_number(density.outer_limit()) + ")");
  }
  if (!(overlap >= 0.0 && 2.0 * overlap < r_out - r_in_)) {
    throw ParameterError("overlap", std::string("must lie in [0, (r_out - r_in)/2), got ") + format_number(overlap));
  }
  if (hypothesis == WallHypothesis::H1) {
    inner_edge_ = r_in_ + overlap;
    outer_edge_ = r_out - overlap;
    amplitude_ = (inner_edge_ / r_in_) / density.velocity(inner_edge_);
    breakpoints_ = {inner_edge_, outer_edge_};
    // U(r') has a square-root singularity at r_in, but H1 only uses it beyond r_in + R_o.
    if (overlap == 0.0) square_root_points_ = {r_in_};
  } else {
    inner_edge_ = r_in_;
    outer_edge_ = r_out;
    amplitude_ = 1.0;
    breakpoints_ = {r_in_, r_out};
    square_root_points_ = {r_in_};
  }
}

double CouetteWallModel::raw(double r_prime) const {
  if (r_prime <= inner_edge_) return r_prime / r_in_;  // rigid rotation omega r'
  if (r_prime >= outer_edge_) return 0.0;
  return amplitude_ * density_->velocity(r_prime);
}

double CouetteWallModel::smoothed(const InfluenceFunction& influence, double r) const {
  return influence.smooth_azimuthal([this](double r_prime) { return raw(r_prime); }, r, breakpoints_,
                                    square_root_points_);
}

}  // namespace sfr
