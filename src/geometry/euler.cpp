#include "geometry/euler.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/enum_names.h"

namespace swoop {

Eigen::Quaterniond yaw_rotation(double yaw_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
}

double degrees_to_radians(double degrees) { return degrees * std::numbers::pi / 180.0; }
double radians_to_degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

Eigen::Matrix3d rotation_matrix(const EulerXYZ& a, RotationConvention convention) {
  const double cr = std::cos(a.roll_rad), sr = std::sin(a.roll_rad);
  const double cp = std::cos(a.pitch_rad), sp = std::sin(a.pitch_rad);
  const double cy = std::cos(a.yaw_rad), sy = std::sin(a.yaw_rad);
  Eigen::Matrix3d rx, ry, rz;
  rx << 1, 0, 0, 0, cr, -sr, 0, sr, cr;
  ry << cp, 0, sp, 0, 1, 0, -sp, 0, cp;
  rz << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
  if (convention == RotationConvention::original_passive) {
    rx.transposeInPlace();
    ry.transposeInPlace();
    rz.transposeInPlace();
  }
  return rz * ry * rx;
}

EulerXYZ euler_of(const Eigen::Matrix3d& r, RotationConvention convention) {
  EulerXYZ a;
  a.pitch_rad = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  if (std::abs(r(2, 0)) < 1.0 - 1e-12) {
    a.roll_rad = std::atan2(r(2, 1), r(2, 2));
    a.yaw_rad = std::atan2(r(1, 0), r(0, 0));
  } else {
    a.yaw_rad = std::atan2(-r(0, 1), r(1, 1));
  }
  // The original's matrices are the active ones of the negated angles.
  if (convention == RotationConvention::original_passive) a = {-a.roll_rad, -a.pitch_rad, -a.yaw_rad};
  return a;
}

}  // namespace swoop
