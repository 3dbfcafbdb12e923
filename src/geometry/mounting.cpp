#include "geometry/mounting.h"

#include <stdexcept>

namespace swoop {

Eigen::Matrix3d CameraMounting::original_axis_map() {
  Eigen::Matrix3d a;
  a << 0, 0, 1,  // body x = camera z (forward)
      1, 0, 0,   // body y = camera x (right)
      0, -1, 0;  // body z = -camera y (up)
  return a;
}

T_body_camera body_from_camera(const CameraMounting& m) {
  const T_body_camera axis_only(m.axis_map, Eigen::Vector3d::Zero());
  if (!axis_only.is_orthogonal(1e-6)) throw std::invalid_argument("camera axis map must be an orthogonal matrix");
  return {rotation_matrix(m.rotation, m.convention) * m.axis_map, m.translation_m};
}

T_world_body world_from_body(const DronePose& pose, const PoseConvention& convention) {
  EulerXYZ attitude = pose.attitude;
  if (convention.negate_pitch) attitude.pitch_rad = -attitude.pitch_rad;
  return {rotation_matrix(attitude, convention.convention), pose.position_m};
}

T_world_camera world_from_camera(const DronePose& pose, const CameraMounting& mounting,
                                 const PoseConvention& convention) {
  return world_from_body(pose, convention) * body_from_camera(mounting);
}

}  // namespace swoop
