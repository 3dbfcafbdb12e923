#include "segmentation/geometric_segmenter.h"

#include <Eigen/Geometry>
#include <algorithm>

#include "core/error.h"
#include "segmentation/cluster_scoring.h"
#include "segmentation/creases.h"
#include "segmentation/object_clusters.h"
#include "segmentation/object_measures.h"

namespace swoop {

namespace {

// Extents are taken in the floor's frame (up = its normal), where an object and the stand under it are stacked,
// not overlapping as their boxes in the tilted camera frame do.
Eigen::Matrix3d floor_from_camera(const std::vector<Plane>& planes) {
  if (planes.empty()) return Eigen::Matrix3d::Identity();
  return Eigen::Quaterniond::FromTwoVectors(planes.front().normal, Eigen::Vector3d::UnitZ()).matrix();
}

// The pixels of the components that ended in `cluster`, within its box.
cv::Mat mask_of(const cv::Mat& labels, const std::vector<std::int32_t>& cluster_of, std::size_t cluster,
                const cv::Rect& box) {
  cv::Mat mask = cv::Mat::zeros(labels.size(), CV_8UC1);
  for (int v = box.y; v < box.y + box.height; ++v) {
    const auto* label = labels.ptr<std::int32_t>(v);
    auto* out = mask.ptr<std::uint8_t>(v);
    for (int u = box.x; u < box.x + box.width; ++u) {
      if (label[u] >= 0 && cluster_of[static_cast<std::size_t>(label[u])] == static_cast<std::int32_t>(cluster)) {
        out[u] = 255;
      }
    }
  }
  return mask;
}

}  // namespace

GeometricSegmenter::GeometricSegmenter(const CameraIntrinsics& intrinsics, GeometricSegmenterConfig config)
    : rays_(shared_ray_table(intrinsics)), config_(config) {}

cv::Mat GeometricSegmenter::depth_in_metres(const cv::Mat& depth) const {
  const CameraIntrinsics& k = rays_->intrinsics();
  if (depth.cols != k.width_px || depth.rows != k.height_px) {
    throw Error(ErrorCode::size_mismatch, "depth image is " + std::to_string(depth.cols) + "x" +
                                              std::to_string(depth.rows) + " but the intrinsics say " +
                                              std::to_string(k.width_px) + "x" + std::to_string(k.height_px));
  }
  cv::Mat metres;
  if (depth.type() == CV_16UC1) {
    depth.convertTo(metres, CV_32F, k.depth_scale_m_per_unit);
  } else if (depth.type() == CV_32FC1) {
    metres = depth.clone();
  } else {
    throw Error(ErrorCode::invalid_argument, "depth image must be 16-bit single channel or 32-bit float metres");
  }
  // Out-of-range and NaN readings become 0, "no reading", so later passes test one thing.
  const auto lo = static_cast<float>(config_.depth_range.min_m), hi = static_cast<float>(config_.depth_range.max_m);
  for (int v = 0; v < metres.rows; ++v) {
    float* row = metres.ptr<float>(v);
    for (int u = 0; u < metres.cols; ++u) {
      if (!(row[u] >= lo && row[u] <= hi)) row[u] = 0.0f;
    }
  }
  return metres;
}

std::vector<Plane> GeometricSegmenter::find_planes(const cv::Mat& depth_m) const {
  return find_support_planes(depth_m, *rays_, config_);
}

FrameGeometry GeometricSegmenter::analyse(const cv::Mat& depth) const {
  FrameGeometry frame;
  frame.depth_m = depth_in_metres(depth);
  frame.planes = find_planes(frame.depth_m);
  const cv::Mat& z = frame.depth_m;
  frame.supported_by = cv::Mat(z.size(), CV_8SC1, cv::Scalar(-1));
  frame.supported_pixels.assign(frame.planes.size(), 0);
  frame.off_support = cv::Mat(z.size(), CV_8UC1, cv::Scalar(0));
  for (int v = 0; v < z.rows; ++v) {
    const float* row = z.ptr<float>(v);
    auto* by = frame.supported_by.ptr<std::int8_t>(v);
    auto* free = frame.off_support.ptr<std::uint8_t>(v);
    for (int u = 0; u < z.cols; ++u) {
      if (row[u] <= 0.0f) continue;
      const Eigen::Vector3d p = rays_->point_m(v * z.cols + u, row[u]);
      const auto plane = std::find_if(frame.planes.begin(), frame.planes.end(),
                                      [&](const Plane& s) { return s.supports(p, config_.plane_threshold_m); });
      if (plane == frame.planes.end()) {
        free[u] = 255;
      } else {
        by[u] = static_cast<std::int8_t>(plane - frame.planes.begin());
        ++frame.supported_pixels[static_cast<std::size_t>(by[u])];
      }
    }
  }
  cut_creases(z, config_, frame.off_support);
  return frame;
}

DepthContinuity GeometricSegmenter::continuity() const {
  return {config_.continuity_ratio, config_.continuity_min_step_m};
}

std::vector<Instance> GeometricSegmenter::segment(const cv::Mat& depth) const { return segment(analyse(depth)); }

std::vector<Instance> GeometricSegmenter::segment(const FrameGeometry& frame) const {
  const cv::Mat& z = frame.depth_m;
  const DepthComponents components =
      depth_components(z, frame.off_support, cv::Rect(0, 0, z.cols, z.rows), continuity());
  const bool size_prior = config_.expected_length_m > 0.0 || config_.expected_width_m > 0.0;
  std::vector<Cluster> clusters = measure_clusters(components, z, *rays_, floor_from_camera(frame.planes), size_prior);
  const std::vector<std::int32_t> cluster_of = merge_object_parts(clusters, components.labels, config_);
  std::vector<Instance> instances;
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    if (clusters[c].merged_into >= 0) continue;
    std::optional<Instance> instance = instance_of(clusters[c], frame.planes, z.size(), config_);
    if (!instance) continue;
    instance->mask = mask_of(components.labels, cluster_of, c, instance->box_px);
    instances.push_back(std::move(*instance));
  }
  measure_objects(instances, frame, *rays_);
  return instances;
}

const ConfigTable<GeometricSegmenterConfig>& geometric_segmenter_fields() {
  using C = GeometricSegmenterConfig;
  static const ConfigTable<C> table = [] {
    ConfigTable<C> t;
    t.value("max_planes", "", "support planes (floor, table) sought", &C::max_planes, Bound::non_negative)
        .value("plane_threshold_m", "m", "closer to a plane than this, or behind it: support, not object",
               &C::plane_threshold_m, Bound::positive)
        .value("min_plane_fraction", "", "a plane holds at least this share of the sampled depth",
               &C::min_plane_fraction, Bound::fraction)
        .value("min_raised_samples", "", "a raised surface (a table top): at least this many upward-facing samples",
               &C::min_raised_samples, Bound::at_least_one)
        .value("max_raised_tilt_rad", "rad", "a raised surface's normals within this of the floor's",
               &C::max_raised_tilt_rad, Bound::positive)
        .value("min_raised_span_m", "m", "a raised surface is at least this wide (wider than what is grasped)",
               &C::min_raised_span_m, Bound::positive)
        .value("ransac_iterations", "", "plane hypotheses tried", &C::ransac_iterations, Bound::at_least_one)
        .value("ransac_subset", "", "points each hypothesis is scored on", &C::ransac_subset, Bound::at_least_one)
        .value("sample_stride_px", "px", "depth sampling for plane fitting", &C::sample_stride_px, Bound::at_least_one)
        .value("continuity_ratio", "", "neighbours join when |dz| < max(continuity_min_step_m, ratio * z)",
               &C::continuity_ratio, Bound::non_negative)
        .value("continuity_min_step_m", "m", "see continuity_ratio", &C::continuity_min_step_m, Bound::non_negative)
        .value("crease_step_px", "px", "a crease between touching objects: depth compared this far to either side",
               &C::crease_step_px, Bound::at_least_one)
        .value("crease_min_length_px", "px", "a crease line at least this tall, and three times taller than wide",
               &C::crease_min_length_px, Bound::at_least_one)
        .value("crease_min_depth_m", "m", "a crease lies this far behind its neighbours' mean, at least",
               &C::crease_min_depth_m, Bound::non_negative)
        .value("crease_per_z2", "1/m", "... or crease_per_z2 * z^2 when more (4 sigma of a D455's noise)",
               &C::crease_per_z2, Bound::non_negative)
        .value("min_pixels", "px", "smaller clusters are dropped", &C::min_pixels, Bound::at_least_one)
        .value("min_extent_m", "m", "a kept cluster's largest 3-D extent, at least", &C::min_extent_m,
               Bound::non_negative)
        .value("max_extent_m", "m", "... and at most", &C::max_extent_m, Bound::positive)
        .value("drop_border_clusters", "", "clusters touching the image border are cut off: dropped",
               &C::drop_border_clusters)
        .value("expected_length_m", "m", "size prior: the target's expected largest extent (0: none)",
               &C::expected_length_m, Bound::non_negative)
        .value("expected_width_m", "m", "size prior: the target's expected smallest extent (0: none)",
               &C::expected_width_m, Bound::non_negative)
        .value("seed", "", "RANSAC's random seed (the same frame gives the same planes)", &C::seed)
        .check([](const C& c) {
          if (!(c.min_extent_m < c.max_extent_m)) throw std::invalid_argument("need min_extent_m < max_extent_m");
        });
    return t;
  }();
  return table;
}

}  // namespace swoop
