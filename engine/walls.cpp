#include "engine/walls.hpp"

#include <cmath>
#include <stdexcept>

namespace sfrdem {

namespace {
bool within(double h_squared, double radius) { return !(h_squared > radius * radius); }
}  // namespace

bool PlaneWall::find_near_contact(const Vec3& x, double radius, double h, const Vec3& displacement,
                                  WallContact& out) const {
  const Vec3 projection = x - h * normal;
  bool over_hole = false;
  Vec3 rim_point;
  if (hole_open && hole == Hole::slot) {
    const double across = (projection - (hole_centre + displacement)).dot(slot_across);
    if (std::fabs(across) < hole_half_width) {
      over_hole = true;
      // Nearest rim line lies on the same side of the slot's centre line.
      rim_point = projection + ((across >= 0.0 ? hole_half_width : -hole_half_width) - across) * slot_across;
    }
  } else if (hole_open && hole == Hole::circle) {
    const Vec3 c = hole_centre + displacement;
    const Vec3 in_plane = projection - c;
    const double rho = in_plane.norm();
    if (rho < hole_radius) {
      over_hole = true;
      const Vec3 dir = rho > 0.0 ? Vec3(in_plane / rho) : Vec3(slot_across);
      rim_point = c + hole_radius * dir;
    }
  }
  if (!over_hole) {
    if (!within(h * h, radius)) return false;
    const Vec3 del = h * normal;
    out.geometry = {del, h * h, std::fabs(h), radius - std::fabs(h), radius};
    out.slot = 0;
  } else {
    const Vec3 del = x - rim_point;
    const double rsq = del.squaredNorm();
    if (!within(rsq, radius)) return false;
    const double r = std::sqrt(rsq);
    out.geometry = {del, rsq, r, radius - r, radius};
    out.slot = 1;
  }
  return true;
}

bool CylinderWall::find_near_contact(const Vec3& radial, double radius, WallContact& out) const {
  const double rho = radial.norm();
  const double gap = this->radius - rho;  // positive inside
  const bool inside = gap > 0.0;
  if ((side == Side::inside && !inside) || (side == Side::outside && inside)) return false;
  if (std::fabs(gap) > radius || rho == 0.0) return false;
  const Vec3 del = (-gap / rho) * radial;
  const double rwall = inside ? -2.0 * this->radius : 2.0 * this->radius;
  out.geometry = {del, gap * gap, std::fabs(gap), radius - std::fabs(gap), radius * rwall / (rwall + radius)};
  out.slot = 0;
  return true;
}

void validate_wall(const Wall& wall) {
  auto parallel = [](const Vec3& a, const Vec3& b) { return a.cross(b).norm() <= 1e-12 * a.norm() * b.norm(); };
  std::visit(
      [&](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, PlaneWall>) {
          if (std::fabs(s.normal.norm() - 1.0) > 1e-12) throw std::invalid_argument("plane normal must be a unit vector");
          if (s.hole == PlaneWall::Hole::slot) {
            if (!(s.hole_half_width > 0.0)) throw std::invalid_argument("slot half width must be positive");
            if (std::fabs(s.slot_across.dot(s.normal)) > 1e-12 || std::fabs(s.slot_across.norm() - 1.0) > 1e-12)
              throw std::invalid_argument("slot direction must be a unit vector in the plane");
          }
          if (s.hole == PlaneWall::Hole::circle && !(s.hole_radius > 0.0))
            throw std::invalid_argument("hole radius must be positive");
          if (wall.motion.angular_velocity.norm() > 0.0 && !parallel(wall.motion.angular_velocity, s.normal))
            throw std::invalid_argument("a plane may rotate only about its normal");
          if (s.hole != PlaneWall::Hole::none && wall.motion.angular_velocity.norm() > 0.0)
            throw std::invalid_argument("a plane with a hole cannot rotate");
        } else {
          if (std::fabs(s.axis.norm() - 1.0) > 1e-12) throw std::invalid_argument("cylinder axis must be a unit vector");
          if (!(s.radius > 0.0)) throw std::invalid_argument("cylinder radius must be positive");
          if (wall.motion.angular_velocity.norm() > 0.0 && !parallel(wall.motion.angular_velocity, s.axis))
            throw std::invalid_argument("a cylinder may rotate only about its axis");
        }
      },
      wall.shape);
  if (wall.coefficients.mu < 0.0 || wall.coefficients.kn <= 0.0 || wall.coefficients.kt < 0.0 ||
      wall.coefficients.gamma_n < 0.0 || wall.coefficients.gamma_t < 0.0)
    throw std::invalid_argument("wall contact coefficients must be non-negative (kn positive)");
}

}  // namespace sfrdem
