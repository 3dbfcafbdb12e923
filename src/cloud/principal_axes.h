#pragma once
// Principal axes of a cloud: PCA of the covariance about the centroid, with the
// extent of the cloud along each axis. Axes are ordered by extent, largest
// first (the grasp planner's "axis of largest extent"), and form a right-handed
// basis with a deterministic sign.

#include <Eigen/Core>

#include "cloud/point_cloud.h"

namespace swoop {

struct PrincipalAxes {
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();      // columns, unit length
  Eigen::Vector3d extents_m = Eigen::Vector3d::Zero();     // along each column of `axes`
  Eigen::Vector3d box_center_m = Eigen::Vector3d::Zero();  // centre of the oriented box the extents span

  Eigen::Vector3d largest_axis() const { return axes.col(0); }
};

// Requires a non-empty cloud (throws swoop::Error(invalid_argument) otherwise).
PrincipalAxes principal_axes(const PointCloud& cloud);

}  // namespace swoop
