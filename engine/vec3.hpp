#pragma once
// Small fixed-size vectors for the engine. Eigen's fixed 3-vectors compile to plain scalar code,
// carry no alignment requirement, and read like the formulas in docs/physics/dem.md.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sfrdem {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

}  // namespace sfrdem
