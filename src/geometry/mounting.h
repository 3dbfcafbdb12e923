#pragma once
// Where the camera sits on the drone, and where the drone is in the world.
//
// Defaults reproduce the original system's arithmetic exactly, so that a flight
// stack that worked with it gets the same world targets from us:
//   p_body  = R(0, -30 deg, 0) * A * p_camera + (0.1267, -0.01, -0.09) m
//   p_world = R(roll, -pitch, yaw) * p_body + drone position
// with R built from the original's transposed ("passive") elementary rotations.
// A is the original's axis map body = (z, x, -y) of the camera optical frame:
// its code took (z, x, y) of a cloud whose y it had negated (it flipped every
// axis, then negated x and z back). A is a reflection, so the original body and
// world frames are left-handed (x forward, y right, z up); a right-handed set-up
// configures its own axis map and the active convention.

#include "core/config_table.h"
#include "geometry/euler.h"
#include "geometry/frames.h"

namespace swoop {

struct CameraMounting {
  Eigen::Matrix3d axis_map = original_axis_map();  // camera axes -> body axes, before the rotation
  EulerXYZ rotation{0.0, degrees_to_radians(-30.0), 0.0};
  Eigen::Vector3d translation_m{0.1267, -0.01, -0.09};
  RotationConvention convention = RotationConvention::original_passive;

  static Eigen::Matrix3d original_axis_map();
};

// How the pose the bridge reports becomes T_world_body.
struct PoseConvention {
  bool negate_pitch = true;  // the original used (roll, -pitch, yaw)
  RotationConvention convention = RotationConvention::original_passive;
};

// The "mounting" and "pose_convention" sections of the configuration.
const ConfigTable<CameraMounting>& mounting_fields();
const ConfigTable<PoseConvention>& pose_convention_fields();

// Drone pose in the world frame, as the bridge sends it.
struct DronePose {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  EulerXYZ attitude;
};

// Throws std::invalid_argument when the axis map is not a signed permutation-like orthogonal matrix.
T_body_camera body_from_camera(const CameraMounting& mounting);
T_world_body world_from_body(const DronePose& pose, const PoseConvention& convention);
// The inverse: the pose whose world_from_body has this rotation (a proper one) and position, e.g. from a
// quaternion of a ROS 2 pose topic.
DronePose drone_pose_of(const Eigen::Vector3d& position_m, const Eigen::Matrix3d& world_from_body_rotation,
                        const PoseConvention& convention);
// The camera of a drone at `pose`: T_world_body * T_body_camera.
T_world_camera world_from_camera(const DronePose& pose, const CameraMounting& mounting,
                                 const PoseConvention& convention);

}  // namespace swoop
