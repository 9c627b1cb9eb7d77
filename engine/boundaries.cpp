#include "engine/boundaries.hpp"

#include <cmath>
#include <stdexcept>

namespace sfrdem {

namespace {
int table_index(int angular, int sx, int sy, int sz) {
  return (angular + 1) + 3 * (sx + 1) + 9 * (sy + 1) + 27 * (sz + 1);
}
Mat3 rotation_about_z(double angle) {
  Mat3 r = Mat3::Identity();
  const double c = std::cos(angle), s = std::sin(angle);
  r(0, 0) = c;
  r(0, 1) = -s;
  r(1, 0) = s;
  r(1, 1) = c;
  return r;
}
double wrapped_angle(const Vec3& x, const Vec3& centre) {
  double theta = std::atan2(x.y() - centre.y(), x.x() - centre.x());
  if (theta < 0.0) theta += 2.0 * M_PI;
  return theta;
}
}  // namespace

Boundaries::Boundaries() { rebuild_transforms(); }

void Boundaries::set_periodic_box(const Vec3& lo, const Vec3& hi, std::array<bool, 3> periodic) {
  for (int a = 0; a < 3; ++a)
    if (periodic[a] && !(hi[a] > lo[a])) throw std::invalid_argument("periodic axis needs hi > lo");
  if (has_wedge() && (periodic[0] || periodic[1]))
    throw std::invalid_argument("a wedge cannot be combined with periodic x or y");
  lo_ = lo;
  hi_ = hi;
  periodic_ = periodic;
  rebuild_transforms();
}

void Boundaries::set_wedge(double angle, const Vec3& centre) {
  if (!(angle > 0.0) || !(angle < 2.0 * M_PI)) throw std::invalid_argument("wedge angle must lie in (0, 2 pi)");
  if (periodic_[0] || periodic_[1]) throw std::invalid_argument("a wedge cannot be combined with periodic x or y");
  wedge_angle_ = angle;
  wedge_centre_ = Vec3(centre.x(), centre.y(), 0.0);
  rebuild_transforms();
}

void Boundaries::rebuild_transforms() {
  transforms_.assign(1, ImageTransform{});
  code_table_.fill(-1);
  code_table_[table_index(0, 0, 0, 0)] = 0;
  const int amax = has_wedge() ? 1 : 0;
  const int xmax = periodic_[0] ? 1 : 0, ymax = periodic_[1] ? 1 : 0, zmax = periodic_[2] ? 1 : 0;
  for (int sz = -zmax; sz <= zmax; ++sz)
    for (int sy = -ymax; sy <= ymax; ++sy)
      for (int sx = -xmax; sx <= xmax; ++sx)
        for (int a = -amax; a <= amax; ++a) {
          if (a == 0 && sx == 0 && sy == 0 && sz == 0) continue;
          ImageTransform t;
          const Vec3 box = hi_ - lo_;
          Vec3 shift(sx * box.x(), sy * box.y(), sz * box.z());
          if (a != 0) {
            t.rotation = rotation_about_z(a * wedge_angle_);
            t.rotates = true;
            shift += wedge_centre_ - t.rotation * wedge_centre_;
          }
          t.shift = shift;
          code_table_[table_index(a, sx, sy, sz)] = static_cast<int>(transforms_.size());
          transforms_.push_back(t);
        }
  if (transforms_.size() > 32) throw std::logic_error("too many image transforms");
}

int Boundaries::code_for(int angular, int sx, int sy, int sz) const {
  return code_table_[table_index(angular, sx, sy, sz)];
}

int Boundaries::remap(Vec3& x, Vec3& v, Vec3& omega) const {
  int shift[3] = {0, 0, 0};
  for (int a = 0; a < 3; ++a) {
    if (!periodic_[a]) continue;
    const double length = hi_[a] - lo_[a];
    if (x[a] < lo_[a]) {
      shift[a] = 1;
      x[a] += length;
      if (x[a] >= hi_[a]) x[a] = lo_[a];  // a value just below lo rounds onto hi
    } else if (x[a] >= hi_[a]) {
      shift[a] = -1;
      x[a] -= length;
      if (x[a] < lo_[a]) x[a] = lo_[a];
    }
  }
  int angular = 0;
  if (has_wedge()) {
    const double theta = wrapped_angle(x, wedge_centre_);
    if (theta >= wedge_angle_) {
      // Past the far face (theta slightly above angle) or below the near face (theta close to 2 pi).
      angular = theta < 0.5 * (wedge_angle_ + 2.0 * M_PI) ? -1 : 1;
      const ImageTransform& rot = transforms_[code_for(angular, 0, 0, 0)];
      x = rot.apply(x);
      v = rot.rotate(v);
      omega = rot.rotate(omega);
    }
  }
  if (angular == 0 && shift[0] == 0 && shift[1] == 0 && shift[2] == 0) return 0;
  return code_for(angular, shift[0], shift[1], shift[2]);
}

void Boundaries::image_codes(const Vec3& x, double reach, std::vector<std::uint8_t>& codes) const {
  int choices[4][3];
  int count[4];
  // Angular choices: an image rotated by +angle lies beyond the far face when x is near the near face.
  count[0] = 1;
  choices[0][0] = 0;
  if (has_wedge()) {
    const double theta = wrapped_angle(x, wedge_centre_);
    const double rho = std::hypot(x.x() - wedge_centre_.x(), x.y() - wedge_centre_.y());
    auto distance_to_face = [&](double angle_to_face) {
      return angle_to_face < 0.5 * M_PI ? rho * std::sin(angle_to_face) : rho;
    };
    if (distance_to_face(theta) < reach) choices[0][count[0]++] = 1;
    if (distance_to_face(wedge_angle_ - theta) < reach) choices[0][count[0]++] = -1;
  }
  for (int a = 0; a < 3; ++a) {
    count[a + 1] = 1;
    choices[a + 1][0] = 0;
    if (!periodic_[a]) continue;
    if (x[a] < lo_[a] + reach) choices[a + 1][count[a + 1]++] = 1;
    if (x[a] >= hi_[a] - reach) choices[a + 1][count[a + 1]++] = -1;
  }
  for (int ia = 0; ia < count[0]; ++ia)
    for (int ix = 0; ix < count[1]; ++ix)
      for (int iy = 0; iy < count[2]; ++iy)
        for (int iz = 0; iz < count[3]; ++iz) {
          const int code = code_for(choices[0][ia], choices[1][ix], choices[2][iy], choices[3][iz]);
          if (code > 0) codes.push_back(static_cast<std::uint8_t>(code));
        }
}

double Boundaries::minimum_image_distance_at(double radius_from_axis) const {
  double d = INFINITY;
  for (int a = 0; a < 3; ++a)
    if (periodic_[a]) d = std::min(d, hi_[a] - lo_[a]);
  if (has_wedge()) d = std::min(d, 2.0 * radius_from_axis * std::sin(0.5 * std::min(wedge_angle_, M_PI)));
  return d;
}

}  // namespace sfrdem
