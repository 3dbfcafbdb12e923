#pragma once
// Voxel-grid downsampling: one point per occupied voxel, at the centroid of the
// position and colour of the points in it. Same grid and arithmetic as Open3D
// 0.16's PointCloud::VoxelDownSample (origin at the minimum bound minus half a
// voxel, sums in input order), so the point sets are identical; the output order
// is the order in which voxels are first occupied, which is deterministic.

#include "cloud/point_cloud.h"

namespace swoop {

class VoxelDownsample {
 public:
  explicit VoxelDownsample(double voxel_size_m);  // throws swoop::Error(invalid_argument) unless > 0

  // Each output point keeps the pixel of the first input point of its voxel.
  // Throws swoop::Error(invalid_argument) when the cloud spans more than 2^21 voxels along an axis.
  PointCloud apply(const PointCloud& cloud) const;

  double voxel_size_m() const { return voxel_size_m_; }

 private:
  double voxel_size_m_;
};

}  // namespace swoop
