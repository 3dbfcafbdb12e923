#pragma once
// Instance segmentation without learned weights, in stages of their own: the support planes (support_planes.h)
// removed, the creases between touching objects cut (creases.h), what remains split into components by depth
// continuity in image space (depth_components.h), the parts of one object merged (object_clusters.h), and the
// clusters of object size kept and scored (cluster_scoring.h).

#include <cstdint>
#include <optional>

#include "geometry/ray_table.h"
#include "segmentation/depth_components.h"
#include "segmentation/geometric_segmenter_config.h"
#include "segmentation/instance.h"
#include "segmentation/support_planes.h"

namespace swoop {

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
  // The support planes of a frame (find_support_planes).
  std::vector<Plane> find_planes(const cv::Mat& depth_m) const;

  const RayTable& rays() const { return *rays_; }
  const GeometricSegmenterConfig& config() const { return config_; }
  DepthContinuity continuity() const;

 private:
  cv::Mat depth_in_metres(const cv::Mat& depth) const;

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
