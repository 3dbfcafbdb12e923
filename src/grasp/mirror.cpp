#include "grasp/mirror.h"

#include "core/error.h"

namespace swoop {

PointCloud rotated_half_turn(const PointCloud& cloud, const Eigen::Vector3d& pivot_m, const Eigen::Vector3d& axis) {
  if (!(axis.norm() > 0.0)) throw Error(ErrorCode::invalid_argument, "half-turn axis has zero length");
  const Eigen::Vector3d a = axis.normalized();
  // Rotation by pi about a: R = 2 a a^T - I.
  const Eigen::Matrix3d half_turn = 2.0 * a * a.transpose() - Eigen::Matrix3d::Identity();
  PointCloud out;
  out.points_m.reserve(cloud.size());
  for (const auto& p : cloud.points_m) out.points_m.push_back(pivot_m + half_turn * (p - pivot_m));
  out.colors_rgb = cloud.colors_rgb;
  if (cloud.has_pixels()) out.pixel_index.assign(cloud.size(), -1);
  return out;
}

PointCloud fuse_with_half_turn(const PointCloud& cloud, const Eigen::Vector3d& pivot_m, const Eigen::Vector3d& axis) {
  PointCloud fused = cloud;
  const PointCloud copy = rotated_half_turn(cloud, pivot_m, axis);
  fused.points_m.insert(fused.points_m.end(), copy.points_m.begin(), copy.points_m.end());
  fused.colors_rgb.insert(fused.colors_rgb.end(), copy.colors_rgb.begin(), copy.colors_rgb.end());
  fused.pixel_index.insert(fused.pixel_index.end(), copy.pixel_index.begin(), copy.pixel_index.end());
  return fused;
}

}  // namespace swoop
