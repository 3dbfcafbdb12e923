#pragma once
// The surfaces objects stand on: the dominant planes of a frame's depth (RANSAC), then the raised surfaces
// parallel to the first (stand and table tops), found as wide patches of upward-facing depth.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "geometry/ray_table.h"
#include "segmentation/geometric_segmenter_config.h"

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

// depth_m: CV_32FC1 metres, 0 where there is no reading. The planes most populous first, then the raised surfaces.
std::vector<Plane> find_support_planes(const cv::Mat& depth_m, const RayTable& rays,
                                       const GeometricSegmenterConfig& config);

}  // namespace swoop
