#pragma once
// Grasp candidates: the points inside a slab through a point, normal to an axis.

#include "cloud/point_cloud.h"

namespace swoop {

struct Slab {
  Eigen::Vector3d center_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit length
  double thickness_m = 0.025;                         // the paper's 2.5 cm

  bool contains(const Eigen::Vector3d& p) const { return std::abs((p - center_m).dot(normal)) <= 0.5 * thickness_m; }
};

// Indices of the points inside the slab, ascending.
std::vector<std::size_t> points_in_slab(const PointCloud& cloud, const Slab& slab);

}  // namespace swoop
