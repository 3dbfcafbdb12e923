#include "cloud/cloud_pipeline.h"

#include <stdexcept>

#include "cloud/radius_outlier_removal.h"
#include "cloud/voxel_downsample.h"
#include "core/enum_names.h"
#include "core/stopwatch.h"

namespace swoop {

namespace {
constexpr EnumNames<FilterOrder, 2> kOrderNames{
    {{{FilterOrder::voxel_then_radius, "voxel_then_radius"}, {FilterOrder::radius_then_voxel, "radius_then_voxel"}}},
    "filter order"};
}  // namespace

std::string to_string(FilterOrder order) { return kOrderNames.name(order); }
FilterOrder filter_order_from_string(const std::string& name) { return kOrderNames.parse(name); }

CloudStageResult filter_cloud(PointCloud cloud, const CloudStageConfig& config) {
  const VoxelDownsample voxel(config.voxel_size_m);
  const RadiusOutlierRemoval radius(config.radius_min_neighbours, config.radius_m);
  CloudStageResult result;
  result.points_masked = cloud.size();
  auto run_voxel = [&] {
    Stopwatch watch;
    cloud = voxel.apply(cloud);
    result.voxel_ms = watch.elapsed_ms();
    result.points_after_voxel = cloud.size();
  };
  auto run_radius = [&] {
    Stopwatch watch;
    cloud = radius.apply(cloud);
    result.radius_ms = watch.elapsed_ms();
    result.points_after_radius = cloud.size();
  };
  if (config.order == FilterOrder::voxel_then_radius) {
    run_voxel();
    run_radius();
  } else {
    run_radius();
    run_voxel();
  }
  if (!cloud.empty()) {
    Stopwatch watch;
    result.axes = principal_axes(cloud);
    result.axes_ms = watch.elapsed_ms();
  }
  result.cloud = std::move(cloud);
  return result;
}

CloudStageResult run_cloud_stage(const MaskedCloudBuilder& builder, const cv::Mat& depth, const cv::Mat& mask,
                                 const cv::Mat& color_bgr, const CloudStageConfig& config) {
  Stopwatch watch;
  PointCloud cloud = builder.build(depth, mask, color_bgr);
  const double deproject_ms = watch.elapsed_ms();
  CloudStageResult result = filter_cloud(std::move(cloud), config);
  result.deproject_ms = deproject_ms;
  return result;
}

}  // namespace swoop
