#pragma once
// The paper's symmetry step: a copy of the cloud rotated 180 degrees about an
// axis through a point stands in for the unseen back of the object.

#include "cloud/point_cloud.h"

namespace swoop {

// Copy rotated by pi about the line through `pivot_m` along `axis` (any length > 0).
// Mirrored points carry no pixel (index -1): they were never seen.
PointCloud rotated_half_turn(const PointCloud& cloud, const Eigen::Vector3d& pivot_m, const Eigen::Vector3d& axis);

// `cloud` followed by its half-turn copy.
PointCloud fuse_with_half_turn(const PointCloud& cloud, const Eigen::Vector3d& pivot_m, const Eigen::Vector3d& axis);

}  // namespace swoop
