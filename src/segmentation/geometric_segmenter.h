#pragma once
// Instance segmentation without learned weights: remove the dominant support
// planes (RANSAC on the depth), split what remains into objects by depth
// continuity in image space, and keep the clusters of object size.

#include <cstdint>
#include <optional>

#include "cloud/rgbd_to_cloud.h"
#include "core/config_table.h"
#include "geometry/ray_table.h"
#include "segmentation/depth_components.h"
#include "segmentation/instance.h"

namespace swoop {

struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, pointing towards the camera
  double offset_m = 0.0;                              // normal . p + offset_m = signed distance
  // A raised surface (a table or stand top, parallel to the floor) supports only the points on it, within
  // radius_m of its centre along the surface: not the half-space behind it, where the floor's objects are,
  // nor whatever else in the room happens to be at its height.
  bool raised = false;
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
  double signed_distance_m(const Eigen::Vector3d& p) const { return normal.dot(p) + offset_m; }
  bool supports(const Eigen::Vector3d& p, double threshold_m) const {
    const double d = signed_distance_m(p);
    if (!raised) return d <= threshold_m;
    const Eigen::Vector3d along = p - centre_m - normal.dot(p - centre_m) * normal;
    return std::abs(d) <= threshold_m && along.norm() <= radius_m;
  }
};

struct GeometricSegmenterConfig {
  DepthRange depth_range{0.1, 3.0};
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

// One frame as the segmenters see it, computed once and shared by them.
struct FrameGeometry {
  cv::Mat depth_m;                    // CV_32FC1; 0 where there is no reading or it lies outside the depth range
  std::vector<Plane> planes;          // find_planes
  cv::Mat supported_by;               // CV_8SC1: the first plane that supports the reading, -1 where none or no reading
  std::vector<int> supported_pixels;  // per plane, of the whole frame
  cv::Mat off_support;                // CV_8UC1, 255 where a reading stands free of every plane
};

class GeometricSegmenter {
 public:
  explicit GeometricSegmenter(const CameraIntrinsics& intrinsics, GeometricSegmenterConfig config = {});

  // depth: CV_16UC1 (units of the depth scale) or CV_32FC1 (metres), at the camera's size.
  // Throws swoop::Error(size_mismatch / invalid_argument) for other images.
  std::vector<Instance> segment(const cv::Mat& depth) const;
  std::vector<Instance> segment(const FrameGeometry& frame) const;

  // Depth in metres, its support planes and what stands free of them; throws as segment does.
  FrameGeometry analyse(const cv::Mat& depth) const;
  // The support planes of a frame, most populous first, then raised surfaces parallel to the first.
  std::vector<Plane> find_planes(const cv::Mat& depth_m) const;

  const RayTable& rays() const { return *rays_; }
  const GeometricSegmenterConfig& config() const { return config_; }
  DepthContinuity continuity() const;

 private:
  cv::Mat depth_in_metres(const cv::Mat& depth) const;
  struct Sample;
  void cut_creases(const cv::Mat& depth_m, cv::Mat& free) const;
  void add_raised_surfaces(const cv::Mat& depth_m, const std::vector<Sample>& samples,
                           std::vector<Plane>& planes) const;
  std::optional<Eigen::Vector3d> normal_at(const cv::Mat& depth_m, int u, int v) const;

  std::shared_ptr<const RayTable> rays_;  // the camera's, shared with the planner's cloud builder
  GeometricSegmenterConfig config_;
};

// The geometric segmenter of the frame's camera, made anew when the camera changes: its ray table belongs to
// one camera.
class GeometryForCamera {
 public:
  explicit GeometryForCamera(const GeometricSegmenterConfig& config) : config_(config) {}
  const GeometricSegmenter& operator()(const CameraIntrinsics& k) {
    if (!segmenter_ || !(segmenter_->rays().intrinsics() == k)) segmenter_.emplace(k, config_);
    return *segmenter_;
  }

 private:
  GeometricSegmenterConfig config_;
  std::optional<GeometricSegmenter> segmenter_;
};

}  // namespace swoop
