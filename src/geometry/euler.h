#pragma once
// Euler angles (roll about x, pitch about y, yaw about z) composed as R = Rz * Ry * Rx.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "core/enum_names.h"

namespace swoop {

enum class RotationConvention {
  // Right-handed active rotations: Rx(a) = [[1,0,0],[0,c,-s],[0,s,c]], and so on.
  active,
  // The original code's elementary matrices, the transposes of the active ones
  // (Rx(a) = [[1,0,0],[0,c,s],[0,-s,c]]), still multiplied as Rz * Ry * Rx.
  original_passive,
};
inline constexpr EnumNames<RotationConvention, 2> kRotationConventionNames{
    {{{RotationConvention::active, "active"}, {RotationConvention::original_passive, "original_passive"}}},
    "rotation convention"};

struct EulerXYZ {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
};

Eigen::Matrix3d rotation_matrix(const EulerXYZ& angles, RotationConvention convention);
// The angles whose rotation_matrix is `rotation` (a proper rotation): pitch in [-pi/2, pi/2]; at gimbal lock
// (pitch +-pi/2) roll is 0 and yaw carries the rest.
EulerXYZ euler_of(const Eigen::Matrix3d& rotation, RotationConvention convention);

// A heading as the rotation about z it is (the grasp yaw as an orientation).
Eigen::Quaterniond yaw_rotation(double yaw_rad);

double degrees_to_radians(double degrees);
double radians_to_degrees(double radians);

}  // namespace swoop
