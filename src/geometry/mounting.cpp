#include "geometry/mounting.h"

#include <cmath>
#include <stdexcept>

#include "geometry/config_values.h"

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

DronePose drone_pose_of(const Eigen::Vector3d& position_m, const Eigen::Matrix3d& rotation,
                        const PoseConvention& convention) {
  DronePose pose{position_m, euler_of(rotation, convention.convention)};
  if (convention.negate_pitch) pose.attitude.pitch_rad = -pose.attitude.pitch_rad;
  return pose;
}

T_world_camera world_from_camera(const DronePose& pose, const CameraMounting& mounting,
                                 const PoseConvention& convention) {
  return world_from_body(pose, convention) * body_from_camera(mounting);
}

namespace {

nlohmann::json axis_map_json(const CameraMounting& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) rows.push_back(ConfigValue<Eigen::Vector3d>::write(m.axis_map.row(r).transpose()));
  return rows;
}

void read_axis_map(CameraMounting& m, const nlohmann::json& rows) {
  if (!rows.is_array() || rows.size() != 3) throw std::invalid_argument("must be 3 rows of 3 numbers");
  Eigen::Matrix3d map;
  for (int r = 0; r < 3; ++r) map.row(r) = ConfigValue<Eigen::Vector3d>::read(rows[static_cast<std::size_t>(r)]);
  if ((map * map.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6) {
    throw std::invalid_argument("must be orthogonal");
  }
  m.axis_map = map;
}

// Degrees as a person writes them: -30, not the -29.999999999999996 that radians give back.
double readable_degrees(double radians) { return std::round(radians_to_degrees(radians) * 1e9) / 1e9; }

nlohmann::json rotation_deg_json(const CameraMounting& m) {
  const EulerXYZ& r = m.rotation;
  return {readable_degrees(r.roll_rad), readable_degrees(r.pitch_rad), readable_degrees(r.yaw_rad)};
}

void read_rotation_deg(CameraMounting& m, const nlohmann::json& j) {
  const Eigen::Vector3d deg = ConfigValue<Eigen::Vector3d>::read(j);
  m.rotation = {degrees_to_radians(deg.x()), degrees_to_radians(deg.y()), degrees_to_radians(deg.z())};
}

}  // namespace

const ConfigTable<CameraMounting>& mounting_fields() {
  static const ConfigTable<CameraMounting> table = [] {
    ConfigTable<CameraMounting> t;
    t.custom("axis_map", "", "camera axes to body axes (rows: body x, y, z), before the rotation", axis_map_json,
             read_axis_map)
        .custom("rotation_deg", "deg", "roll, pitch, yaw of the camera on the body (the original's -30 deg pitch)",
                rotation_deg_json, read_rotation_deg)
        .value("translation_m", "m", "the camera's origin in the body frame", &CameraMounting::translation_m)
        .choice("rotation_convention", kRotationConventionNames, "how the three angles compose",
                &CameraMounting::convention);
    return t;
  }();
  return table;
}

const ConfigTable<PoseConvention>& pose_convention_fields() {
  static const ConfigTable<PoseConvention> table = [] {
    ConfigTable<PoseConvention> t;
    t.value("negate_pitch", "", "the bridge's pitch is negated (the original used roll, -pitch, yaw)",
            &PoseConvention::negate_pitch)
        .choice("rotation_convention", kRotationConventionNames, "how the bridge's angles compose",
                &PoseConvention::convention);
    return t;
  }();
  return table;
}

}  // namespace swoop
