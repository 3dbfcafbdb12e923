#include "reference/open3d_reference.h"

#include <omp.h>
#include <open3d/camera/PinholeCameraIntrinsic.h>
#include <open3d/geometry/BoundingVolume.h>
#include <open3d/geometry/Image.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/geometry/RGBDImage.h>
#include <open3d/utility/Logging.h>

#include <opencv2/imgproc.hpp>

namespace swoop::reference {

void use_single_thread() { omp_set_num_threads(1); }

open3d::geometry::PointCloud to_open3d(const PointCloud& cloud) {
  open3d::geometry::PointCloud o3d;
  o3d.points_ = cloud.points_m;
  for (const auto& c : cloud.colors_rgb) o3d.colors_.push_back(c.cast<double>());
  return o3d;
}

PointCloud from_open3d(const open3d::geometry::PointCloud& o3d) {
  PointCloud cloud;
  cloud.points_m = o3d.points_;
  for (const auto& c : o3d.colors_) cloud.colors_rgb.push_back(c.cast<float>());
  return cloud;
}

PointCloud voxel_downsample(const PointCloud& cloud, double voxel_size_m) {
  return from_open3d(*to_open3d(cloud).VoxelDownSample(voxel_size_m));
}

std::vector<std::size_t> radius_inliers(const PointCloud& cloud, int min_neighbours, double radius_m) {
  auto [filtered, indices] = to_open3d(cloud).RemoveRadiusOutliers(static_cast<std::size_t>(min_neighbours), radius_m);
  return indices;
}

Eigen::Vector3d OrientedBox::largest_axis() const {
  Eigen::Index i = 0;
  extents_m.maxCoeff(&i);
  return rotation.col(i);
}

namespace {

OrientedBox box_of(const open3d::geometry::PointCloud& o3d) {
  const auto obb = o3d.GetOrientedBoundingBox(true);
  return {obb.center_, obb.R_, obb.extent_};
}

open3d::geometry::Image to_open3d_image(const cv::Mat& m) {
  open3d::geometry::Image image;
  image.Prepare(m.cols, m.rows, m.channels(), static_cast<int>(m.elemSize1()));
  const cv::Mat contiguous = m.isContinuous() ? m : m.clone();
  std::copy(contiguous.datastart, contiguous.dataend, image.data_.begin());
  return image;
}

}  // namespace

OrientedBox robust_oriented_box(const PointCloud& cloud) {
  open3d::utility::SetVerbosityLevel(open3d::utility::VerbosityLevel::Error);
  return box_of(to_open3d(cloud));
}

namespace {

std::shared_ptr<open3d::geometry::PointCloud> cloud_from_rgbd(const open3d::camera::PinholeCameraIntrinsic& pinhole,
                                                              const cv::Mat& depth, const cv::Mat& color_bgr,
                                                              double depth_scale, double max_depth_m) {
  if (color_bgr.empty()) {
    return open3d::geometry::PointCloud::CreateFromDepthImage(to_open3d_image(depth), pinhole,
                                                              Eigen::Matrix4d::Identity(), depth_scale, max_depth_m);
  }
  cv::Mat rgb;
  cv::cvtColor(color_bgr, rgb, cv::COLOR_BGR2RGB);
  const auto rgbd = open3d::geometry::RGBDImage::CreateFromColorAndDepth(to_open3d_image(rgb), to_open3d_image(depth),
                                                                         depth_scale, max_depth_m, false);
  return open3d::geometry::PointCloud::CreateFromRGBDImage(*rgbd, pinhole);
}

}  // namespace

std::shared_ptr<open3d::geometry::PointCloud> build_masked_cloud(const CameraIntrinsics& k, const cv::Mat& depth,
                                                                 const cv::Mat& mask, const cv::Mat& color_bgr,
                                                                 double max_depth_m, MaskingStyle style) {
  const open3d::camera::PinholeCameraIntrinsic pinhole(k.width_px, k.height_px, k.fx_px, k.fy_px, k.cx_px, k.cy_px);
  const double depth_scale = 1.0 / k.depth_scale_m_per_unit;
  if (style == MaskingStyle::masked_depth || color_bgr.empty()) {
    cv::Mat masked_depth = cv::Mat::zeros(depth.size(), depth.type());
    depth.copyTo(masked_depth, mask);
    return cloud_from_rgbd(pinhole, masked_depth, color_bgr, depth_scale, max_depth_m);
  }
  cv::Mat masked_color = cv::Mat::zeros(color_bgr.size(), color_bgr.type());
  color_bgr.copyTo(masked_color, mask);
  const auto full = cloud_from_rgbd(pinhole, depth, masked_color, depth_scale, max_depth_m);
  std::vector<std::size_t> coloured;
  for (std::size_t i = 0; i < full->colors_.size(); ++i) {
    if (full->colors_[i] != Eigen::Vector3d::Zero()) coloured.push_back(i);
  }
  return full->SelectByIndex(coloured);
}

CloudStageSummary run_cloud_stage(const CameraIntrinsics& k, const cv::Mat& depth, const cv::Mat& mask,
                                  const cv::Mat& color_bgr, const CloudStageConfig& config, MaskingStyle style) {
  std::shared_ptr<open3d::geometry::PointCloud> cloud =
      build_masked_cloud(k, depth, mask, color_bgr, config.depth_range.max_m, style);
  if (config.order == FilterOrder::voxel_then_radius) {
    cloud = cloud->VoxelDownSample(config.voxel_size_m);
    cloud = std::get<0>(
        cloud->RemoveRadiusOutliers(static_cast<std::size_t>(config.radius_min_neighbours), config.radius_m));
  } else {
    cloud = std::get<0>(
        cloud->RemoveRadiusOutliers(static_cast<std::size_t>(config.radius_min_neighbours), config.radius_m));
    cloud = cloud->VoxelDownSample(config.voxel_size_m);
  }
  CloudStageSummary summary;
  summary.points = cloud->points_.size();
  if (summary.points >= 4) {
    summary.centroid_m = std::get<0>(cloud->ComputeMeanAndCovariance());
    summary.box = box_of(*cloud);
  }
  return summary;
}

}  // namespace swoop::reference
