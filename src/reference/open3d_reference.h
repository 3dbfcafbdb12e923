#pragma once
// The same steps done with Open3D 0.16 calls, the way the original system did
// them: the yardstick that equivalence tests and benchmarks compare against.

#include <opencv2/core.hpp>

#include "cloud/cloud_pipeline.h"
#include "geometry/camera_intrinsics.h"

namespace open3d::geometry {
class PointCloud;
}

namespace swoop::reference {

// Limits Open3D's OpenMP loops to one thread, for single-thread comparisons.
void use_single_thread();

open3d::geometry::PointCloud to_open3d(const PointCloud& cloud);
PointCloud from_open3d(const open3d::geometry::PointCloud& cloud);

PointCloud voxel_downsample(const PointCloud& cloud, double voxel_size_m);
std::vector<std::size_t> radius_inliers(const PointCloud& cloud, int min_neighbours, double radius_m);

struct OrientedBox {
  Eigen::Vector3d center_m;
  Eigen::Matrix3d rotation;  // columns are the box axes
  Eigen::Vector3d extents_m;
  Eigen::Vector3d largest_axis() const;
};
// Open3D's robust oriented bounding box, the original's "largest axis" source.
OrientedBox robust_oriented_box(const PointCloud& cloud);

struct CloudStageSummary {
  std::size_t points = 0;
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();
  OrientedBox box;
};

// Masked RGB-D -> Open3D cloud -> VoxelDownSample -> RemoveRadiusOutliers ->
// ComputeMeanAndCovariance + robust OBB. Open3D's pinhole model ignores lens distortion.
CloudStageSummary run_cloud_stage(const CameraIntrinsics& intrinsics, const cv::Mat& depth, const cv::Mat& mask,
                                  const cv::Mat& color_bgr, const CloudStageConfig& config);

}  // namespace swoop::reference
