#pragma once
// The depth components of a frame as clusters (their statistics), and the parts of one object merged: a mug's
// inside and its wall, a bottle's neck and its shoulder, which a depth step or a crease split apart.

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <set>
#include <vector>

#include "geometry/ray_table.h"
#include "segmentation/depth_components.h"
#include "segmentation/geometric_segmenter_config.h"

namespace swoop {

// One depth component's statistics: pixels, image box, extents in the floor's frame (up = its normal), sampled
// depths and, for a size prior, sampled points.
struct Cluster {
  int pixels = 0;
  int min_u = 1 << 30, min_v = 1 << 30, max_u = -1, max_v = -1;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  std::vector<float> depth_samples;
  std::vector<Eigen::Vector3f> point_samples;  // in the floor's frame, the same pixels, for a size prior only
  int merged_into = -1;

  cv::Rect box() const { return {min_u, min_v, max_u - min_u + 1, max_v - min_v + 1}; }
  void absorb(Cluster& other) {
    pixels += other.pixels;
    min_u = std::min(min_u, other.min_u), max_u = std::max(max_u, other.max_u);
    min_v = std::min(min_v, other.min_v), max_v = std::max(max_v, other.max_v);
    lo = lo.cwiseMin(other.lo), hi = hi.cwiseMax(other.hi);
    depth_samples.insert(depth_samples.end(), other.depth_samples.begin(), other.depth_samples.end());
    point_samples.insert(point_samples.end(), other.point_samples.begin(), other.point_samples.end());
  }
};

// Every component of `components` measured on depth_m (CV_32FC1 metres), its points turned into the floor's frame;
// keep_points: sample points for a size prior.
std::vector<Cluster> measure_clusters(const DepthComponents& components, const cv::Mat& depth_m, const RayTable& rays,
                                      const Eigen::Matrix3d& floor_from_camera, bool keep_points);

// For each cluster, the clusters with a pixel at most 6 pixels (a cut crease) to its right or below.
std::vector<std::set<std::int32_t>> touching_clusters(const cv::Mat& labels, std::size_t count);

// Parts of one object that a depth step splits apart (a mug's inside and its
// wall) overlap in the image and in space, and side by side: over most of the
// shorter one's height (z, up from the floor). An object and the stand it stands
// on, once the stand's top is removed, touch at one height only.
bool same_object(const Cluster& a, const Cluster& b, double margin_m, double support_gap_m);

// Larger clusters absorb the smaller parts of the same object they touch in the image (within the width of a cut
// crease): not the objects standing inside a bin's walls. Marks the absorbed ones (merged_into) and returns, for
// each component, the cluster it now belongs to.
std::vector<std::int32_t> merge_object_parts(std::vector<Cluster>& clusters, const cv::Mat& labels,
                                             const GeometricSegmenterConfig& config);

}  // namespace swoop
