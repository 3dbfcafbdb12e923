#pragma once
// The cloud stage as one call: masked RGB-D (or a ready cloud) -> filtered
// object cloud -> principal axes, with point counts and timings per step.

#include <opencv2/core.hpp>
#include <string>

#include "cloud/principal_axes.h"
#include "cloud/rgbd_to_cloud.h"
#include "core/config_table.h"
#include "core/enum_names.h"

namespace swoop {

enum class FilterOrder { voxel_then_radius, radius_then_voxel };
inline constexpr EnumNames<FilterOrder, 2> kFilterOrderNames{
    {{{FilterOrder::voxel_then_radius, "voxel_then_radius"}, {FilterOrder::radius_then_voxel, "radius_then_voxel"}}},
    "filter order"};

struct CloudStageConfig {
  DepthRange depth_range;
  double voxel_size_m = 0.01;      // the original's 1 cm
  int radius_min_neighbours = 16;  // the original's 16 neighbours ...
  double radius_m = 0.05;          // ... within 5 cm
  FilterOrder order = FilterOrder::voxel_then_radius;
};

// The "cloud" section of the configuration (its depth range also bounds what the segmenters see).
const ConfigTable<CloudStageConfig>& cloud_stage_fields();

struct CloudStageResult {
  PointCloud cloud;  // filtered, camera frame
  PrincipalAxes axes;
  std::size_t points_masked = 0;
  std::size_t points_after_voxel = 0;
  std::size_t points_after_radius = 0;
  double deproject_ms = 0.0;
  double voxel_ms = 0.0;
  double radius_ms = 0.0;
  double axes_ms = 0.0;
};

// Filters a cloud and computes its axes; an empty result has zero axes and counts.
CloudStageResult filter_cloud(PointCloud cloud, const CloudStageConfig& config);

// Builds the masked cloud, then as filter_cloud. Throws what MaskedCloudBuilder::build throws.
CloudStageResult run_cloud_stage(const MaskedCloudBuilder& builder, const cv::Mat& depth, const cv::Mat& mask,
                                 const cv::Mat& color_bgr, const CloudStageConfig& config);

}  // namespace swoop
