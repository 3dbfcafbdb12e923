#pragma once
// The same steps done with Open3D 0.16 calls, the way the original system did
// them: the yardstick that equivalence tests and benchmarks compare against.

#include <memory>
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

// How the masked cloud is made before the filters.
enum class MaskingStyle {
  // Depth outside the mask is zeroed first, so Open3D only builds the object's points.
  masked_depth,
  // The original's way: the colour image is masked (bitwise and), Open3D builds
  // the whole frame's cloud, and the black (masked-out) points are dropped.
  original_black_points,
};

// The masked cloud as Open3D builds it (no filters).
std::shared_ptr<open3d::geometry::PointCloud> build_masked_cloud(const CameraIntrinsics& intrinsics,
                                                                 const cv::Mat& depth, const cv::Mat& mask,
                                                                 const cv::Mat& color_bgr, double max_depth_m,
                                                                 MaskingStyle style);

// Masked RGB-D -> Open3D cloud -> VoxelDownSample -> RemoveRadiusOutliers ->
// ComputeMeanAndCovariance + robust OBB. Open3D's pinhole model ignores lens distortion.
CloudStageSummary run_cloud_stage(const CameraIntrinsics& intrinsics, const cv::Mat& depth, const cv::Mat& mask,
                                  const cv::Mat& color_bgr, const CloudStageConfig& config,
                                  MaskingStyle style = MaskingStyle::masked_depth);

}  // namespace swoop::reference
