#include "measure/profile_frame.hpp"

#include "engine/boundaries.hpp"
#include "measure/profile_serialization.hpp"
#include "engine/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

namespace sfrdem {

PeriodicImages PeriodicImages::of(const Boundaries& boundaries) {
  PeriodicImages images;
  for (int a = 0; a < 3; ++a) images.periodic[a] = boundaries.periodic(a);
  images.lo = boundaries.lo();
  images.hi = boundaries.hi();
  images.wedge_angle = boundaries.has_wedge() ? boundaries.wedge_angle() : 0.0;
  images.wedge_centre = boundaries.has_wedge() ? boundaries.wedge_centre() : Vec3::Zero();
  return images;
}

namespace {
// Into (-period/2, period/2]: ceil(q - 1/2) is the multiple nearest q, ties going down.
double wrap(double angle, double period) { return angle - period * std::ceil(angle / period - 0.5); }
}  // namespace

AngularStep angular_displacement(double raw, double wedge_angle) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  AngularStep best{wrap(raw, kTwoPi), 0};
  if (wedge_angle > 0.0) {
    for (int turns : {-1, 1}) {
      const double candidate = wrap(raw - turns * wedge_angle, kTwoPi);
      if (std::abs(candidate) < std::abs(best.dtheta)) best = {candidate, turns};
    }
  }
  return best;
}

Vec3 PeriodicImages::nearest_image(const Vec3& from, const Vec3& to) const {
  Vec3 image = to;
  if (has_wedge()) {
    const double cx = wedge_centre.x(), cy = wedge_centre.y();
    const double theta_from = std::atan2(from.y() - cy, from.x() - cx);
    const double theta_to = std::atan2(to.y() - cy, to.x() - cx);
    const int turns = angular_displacement(theta_to - theta_from, wedge_angle).turns;
    if (turns != 0) {
      const double c = std::cos(-turns * wedge_angle), s = std::sin(-turns * wedge_angle);
      const double px = to.x() - cx, py = to.y() - cy;
      image.x() = cx + c * px - s * py;
      image.y() = cy + s * px + c * py;
    }
  }
  for (int a = 0; a < 3; ++a) {
    if (!periodic[a]) continue;
    const double length = hi[a] - lo[a];
    image[a] -= length * std::round((image[a] - from[a]) / length);
  }
  return image;
}

Vec3 PeriodicImages::wrapped(Vec3 x) const {
  for (int a = 0; a < 3; ++a) {
    if (!periodic[a]) continue;
    const double length = hi[a] - lo[a];
    x[a] -= length * std::floor((x[a] - lo[a]) / length);
    if (x[a] >= hi[a]) x[a] = lo[a];  // a point a rounding error below lo lands on hi
  }
  return x;
}

PositionFrame capture_positions(const Simulation& simulation) {
  PositionFrame frame;
  frame.step = simulation.step_count();
  frame.time = simulation.time();
  frame.images = PeriodicImages::of(simulation.boundaries());
  frame.id = simulation.particles().id;
  frame.x = simulation.particles().x;
  return frame;
}

namespace {

std::vector<std::uint32_t> order_by_id(const PositionFrame& frame, const char* which) {
  std::vector<std::uint32_t> order(frame.size());
  std::iota(order.begin(), order.end(), 0u);
  const auto& id = frame.id;
  if (!std::is_sorted(id.begin(), id.end()))
    std::sort(order.begin(), order.end(), [&](std::uint32_t i, std::uint32_t j) { return id[i] < id[j]; });
  for (std::size_t k = 1; k < order.size(); ++k) {
    if (id[order[k]] == id[order[k - 1]])
      throw std::invalid_argument(std::string("the ") + which + " frame (step " + std::to_string(frame.step) +
                                  ") holds particle id " + std::to_string(id[order[k]]) + " twice");
  }
  return order;
}

}  // namespace

std::vector<std::pair<std::uint32_t, std::uint32_t>> match_by_id(const PositionFrame& a, const PositionFrame& b) {
  if (a.x.size() != a.id.size() || b.x.size() != b.id.size())
    throw std::invalid_argument("a position frame has different numbers of ids and positions");
  const auto order_a = order_by_id(a, "first");
  const auto order_b = order_by_id(b, "second");
  std::vector<std::pair<std::uint32_t, std::uint32_t>> matched;
  matched.reserve(std::min(a.size(), b.size()));
  std::size_t i = 0, j = 0;
  while (i < order_a.size() && j < order_b.size()) {
    const auto ida = a.id[order_a[i]], idb = b.id[order_b[j]];
    if (ida < idb) {
      ++i;
    } else if (idb < ida) {
      ++j;
    } else {
      matched.emplace_back(order_a[i++], order_b[j++]);
    }
  }
  return matched;
}

void save_frame(std::ostream& out, const PositionFrame& frame) {
  using namespace binary;
  put_u64(out, frame.step);
  put_f64(out, frame.time);
  const auto& im = frame.images;
  put_u32(out, (im.periodic[0] ? 1u : 0u) | (im.periodic[1] ? 2u : 0u) | (im.periodic[2] ? 4u : 0u));
  put_vec3(out, im.lo);
  put_vec3(out, im.hi);
  put_f64(out, im.wedge_angle);
  put_vec3(out, im.wedge_centre);
  put_u64(out, frame.size());
  for (std::size_t k = 0; k < frame.size(); ++k) {
    put_u64(out, frame.id[k]);
    put_vec3(out, frame.x[k]);
  }
}

PositionFrame load_frame(binary::Reader& in) {
  PositionFrame frame;
  frame.step = in.u64();
  frame.time = in.f64();
  const std::uint32_t mask = in.u32();
  for (int a = 0; a < 3; ++a) frame.images.periodic[a] = (mask >> a) & 1u;
  frame.images.lo = in.vec3();
  frame.images.hi = in.vec3();
  frame.images.wedge_angle = in.f64();
  frame.images.wedge_centre = in.vec3();
  const auto n = in.count(std::uint64_t{1} << 32);
  frame.id.reserve(binary::reserve_for(n));
  frame.x.reserve(binary::reserve_for(n));
  for (std::uint64_t k = 0; k < n; ++k) {
    frame.id.push_back(in.u64());
    frame.x.push_back(in.vec3());
  }
  return frame;
}

}  // namespace sfrdem
