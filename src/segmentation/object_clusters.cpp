#include "segmentation/object_clusters.h"

#include <algorithm>
#include <numeric>

namespace swoop {

namespace {

constexpr double kMinSharedColumns = 0.5;
constexpr int kTouchGapPx = 6;

}  // namespace

std::vector<Cluster> measure_clusters(const DepthComponents& components, const cv::Mat& depth_m, const RayTable& rays,
                                      const Eigen::Matrix3d& floor_from_camera, bool keep_points) {
  const cv::Mat& labels = components.labels;
  const int width = depth_m.cols;
  std::vector<Cluster> clusters(static_cast<std::size_t>(components.count));
  for (int v = 0; v < depth_m.rows; ++v) {
    const float* row = depth_m.ptr<float>(v);
    const auto* label = labels.ptr<std::int32_t>(v);
    for (int u = 0; u < width; ++u) {
      if (label[u] < 0) continue;
      Cluster& cl = clusters[static_cast<std::size_t>(label[u])];
      ++cl.pixels;
      cl.min_u = std::min(cl.min_u, u), cl.max_u = std::max(cl.max_u, u);
      cl.min_v = std::min(cl.min_v, v), cl.max_v = std::max(cl.max_v, v);
      const Eigen::Vector3d p = floor_from_camera * rays.point_m(v * width + u, row[u]);
      cl.lo = cl.lo.cwiseMin(p), cl.hi = cl.hi.cwiseMax(p);
      if ((u + v) % 4 == 0) {
        cl.depth_samples.push_back(row[u]);
        if (keep_points) cl.point_samples.push_back(p.cast<float>());
      }
    }
  }
  return clusters;
}

std::vector<std::set<std::int32_t>> touching_clusters(const cv::Mat& labels, std::size_t count) {
  if (count < 2) return std::vector<std::set<std::int32_t>>(count);
  std::vector<std::uint64_t> pairs;  // (a << 32 | b), a < b; neighbouring pixels repeat a pair: skip repeats
  std::uint64_t last = ~std::uint64_t{0};
  const auto add = [&](std::int32_t a, std::int32_t b) {
    if (b < 0 || a == b) return;
    const std::uint64_t pair =
        static_cast<std::uint64_t>(std::min(a, b)) << 32 | static_cast<std::uint32_t>(std::max(a, b));
    if (pair != last) pairs.push_back(last = pair);
  };
  // A pixel whose right (lower) neighbour has its label finds nothing that neighbour does not find going right
  // (down): only the last pixel of each run looks.
  for (int v = 0; v < labels.rows; ++v) {
    const auto* row = labels.ptr<std::int32_t>(v);
    const auto* below = v + 1 < labels.rows ? labels.ptr<std::int32_t>(v + 1) : nullptr;
    for (int u = 0; u < labels.cols; ++u) {
      if (row[u] < 0) continue;
      if (u + 1 < labels.cols && row[u + 1] != row[u]) {
        for (int d = 1; d <= kTouchGapPx && u + d < labels.cols; ++d) add(row[u], row[u + d]);
      }
      if (below && below[u] != row[u]) {
        for (int d = 1; d <= kTouchGapPx && v + d < labels.rows; ++d) add(row[u], labels.ptr<std::int32_t>(v + d)[u]);
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  std::vector<std::set<std::int32_t>> touching(count);
  for (const std::uint64_t pair : pairs) {
    const auto a = static_cast<std::int32_t>(pair >> 32), b = static_cast<std::int32_t>(pair & 0xFFFFFFFFu);
    touching[static_cast<std::size_t>(a)].insert(b);
    touching[static_cast<std::size_t>(b)].insert(a);
  }
  return touching;
}

bool same_object(const Cluster& a, const Cluster& b, double margin_m, double support_gap_m) {
  if ((a.box() & b.box()).area() == 0) return false;
  const Eigen::Array3d overlap = a.hi.cwiseMin(b.hi).array() - a.lo.cwiseMax(b.lo).array();
  if (!(overlap.head<2>() >= -margin_m).all()) return false;
  // One object's parts lie one behind the other or one on the other in the image (a mug's inside above its
  // front wall, a handle against it): they share most of the narrower one's columns. Two objects side by side
  // only touch, column to column.
  const int shared_columns = std::min(a.max_u, b.max_u) - std::max(a.min_u, b.min_u) + 1;
  const int narrower = std::min(a.max_u - a.min_u, b.max_u - b.min_u) + 1;
  if (shared_columns < kMinSharedColumns * narrower) return false;
  const double shorter_m = std::min(a.hi.z() - a.lo.z(), b.hi.z() - b.lo.z());
  // Heights that overlap, or a part on top of another where a crease was cut (a bottle's neck on its shoulder,
  // seen from above), meeting within less than the removed band of a support surface: an object on a stand is
  // further from the stand.
  return overlap.z() >= 0.25 * shorter_m || overlap.z() > -support_gap_m;
}

std::vector<std::int32_t> merge_object_parts(std::vector<Cluster>& clusters, const cv::Mat& labels,
                                             const GeometricSegmenterConfig& config) {
  std::vector<std::set<std::int32_t>> touching = touching_clusters(labels, clusters.size());
  std::vector<std::size_t> order(clusters.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return clusters[a].pixels > clusters[b].pixels; });
  for (std::size_t i = 0; i < order.size(); ++i) {
    Cluster& big = clusters[order[i]];
    if (big.merged_into >= 0 || big.pixels < config.min_pixels) continue;
    for (std::size_t j = i + 1; j < order.size(); ++j) {
      Cluster& small = clusters[order[j]];
      const auto b = static_cast<std::int32_t>(order[i]), s = static_cast<std::int32_t>(order[j]);
      if (small.merged_into < 0 && touching[order[i]].count(s) &&
          same_object(big, small, config.continuity_min_step_m, config.plane_threshold_m)) {
        big.absorb(small);
        small.merged_into = b;
        for (std::int32_t n : touching[order[j]]) {
          if (n != b) touching[order[i]].insert(n);
        }
      }
    }
  }
  std::vector<std::int32_t> cluster_of(clusters.size());
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    cluster_of[c] = clusters[c].merged_into >= 0 ? clusters[c].merged_into : static_cast<std::int32_t>(c);
  }
  return cluster_of;
}

}  // namespace swoop
