#include "cloud/cloud_pipeline.h"

#include <stdexcept>

#include "cloud/radius_outlier_removal.h"
#include "cloud/voxel_downsample.h"
#include "core/enum_names.h"
#include "core/stopwatch.h"

namespace swoop {

const ConfigTable<CloudStageConfig>& cloud_stage_fields() {
  static const ConfigTable<CloudStageConfig> table = [] {
    ConfigTable<CloudStageConfig> t;
    t.value(
         "min_depth_m", "m", "nearer depth readings are dropped, for the cloud and the segmenters",
         [](auto& c) -> auto& { return c.depth_range.min_m; }, Bound::non_negative)
        .value(
            "max_depth_m", "m", "farther depth readings are dropped likewise",
            [](auto& c) -> auto& { return c.depth_range.max_m; }, Bound::positive)
        .value("voxel_size_m", "m", "voxel down-sampling's cell (the original's 1 cm)", &CloudStageConfig::voxel_size_m,
               Bound::positive)
        .value("radius_m", "m", "radius outlier removal: neighbours are counted within this (the original's 5 cm)",
               &CloudStageConfig::radius_m, Bound::positive)
        .value("radius_min_neighbours", "", "radius outlier removal: points with fewer are dropped (the original's 16)",
               &CloudStageConfig::radius_min_neighbours, Bound::at_least_one)
        .choice("filter_order", kFilterOrderNames, "which filter runs first", &CloudStageConfig::order)
        .check([](const CloudStageConfig& c) {
          if (!(c.depth_range.min_m < c.depth_range.max_m))
            throw std::invalid_argument("need min_depth_m < max_depth_m");
        });
    return t;
  }();
  return table;
}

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
