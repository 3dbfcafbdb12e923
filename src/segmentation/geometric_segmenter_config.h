#pragma once
// The geometric segmenter's settings, apart so that each of its stages (support planes, creases, clusters,
// scoring) can take them without the segmenter.

#include <cstdint>

#include "cloud/rgbd_to_cloud.h"
#include "core/config_table.h"

namespace swoop {

struct GeometricSegmenterConfig {
  DepthRange depth_range;  // not a setting of its own: segmenter_config() gives it the cloud's
  int max_planes = 2;
  double plane_threshold_m = 0.012;  // closer to a plane than this (or behind it): support, not object
  double min_plane_fraction = 0.2;   // a plane must hold this share of the sampled depth
  // A raised surface: a connected patch of this many depth samples facing up (normal within the tilt of the
  // floor's), this wide (wider than what is grasped, so no object's own top).
  int min_raised_samples = 25;
  double max_raised_tilt_rad = 0.44;  // 25 degrees: normals from noisy depth at 2 m scatter by about 10
  double min_raised_span_m = 0.25;
  int ransac_iterations = 200;
  int ransac_subset = 800;         // points each hypothesis is scored on
  int sample_stride_px = 4;        // depth sampling for plane fitting
  double continuity_ratio = 0.03;  // neighbours join when |dz| < max(min step, ratio * z)
  double continuity_min_step_m = 0.01;
  // Concave creases between touching objects: a pixel further behind the mean of its neighbours
  // crease_step_px to either side than max(crease_min_depth_m, crease_per_z2 * z^2) is a boundary. The z^2 term
  // is 4 sigma of a D455's noise on that difference (sigma_z = 2.2 mm at 1 m, growing with z^2), so noise alone
  // rarely cuts; at 1 m two touching bottles meet 2 cm behind the mean.
  int crease_step_px = 3;
  int crease_min_length_px = 12;  // a crease line at least this tall, and three times taller than wide
  float crease_min_depth_m = 0.004f;
  float crease_per_z2 = 0.011f;
  int min_pixels = 150;
  double min_extent_m = 0.03;  // largest 3-D extent of a kept cluster
  double max_extent_m = 0.6;
  bool drop_border_clusters = true;  // clusters touching the image border are cut off: dropped
  // Optional size prior (0 = none): the expected largest and smallest extents of the target.
  double expected_length_m = 0.0;
  double expected_width_m = 0.0;
  std::uint32_t seed = 1;
};

// The "segmentation.geometric" section of the configuration. Its depth range is the cloud's (cloud_stage_fields).
const ConfigTable<GeometricSegmenterConfig>& geometric_segmenter_fields();

}  // namespace swoop
