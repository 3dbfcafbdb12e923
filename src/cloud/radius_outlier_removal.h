#pragma once
// Radius outlier removal with Open3D's definition: a point is kept when at least
// `min_neighbours` other points lie strictly within `radius_m` of it (Open3D
// 0.16: neighbour count including the point itself > nb_points).

#include "cloud/point_cloud.h"

namespace swoop {

class RadiusOutlierRemoval {
 public:
  // Throws swoop::Error(invalid_argument) unless min_neighbours >= 1 and radius > 0.
  RadiusOutlierRemoval(int min_neighbours, double radius_m);

  // Indices of the kept points, ascending.
  std::vector<std::size_t> inliers(const PointCloud& cloud) const;
  PointCloud apply(const PointCloud& cloud) const;

  int min_neighbours() const { return min_neighbours_; }
  double radius_m() const { return radius_m_; }

 private:
  int min_neighbours_;
  double radius_m_;
};

}  // namespace swoop
