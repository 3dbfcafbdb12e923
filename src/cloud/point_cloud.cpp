#include "cloud/point_cloud.h"

#include <algorithm>
#include <cstring>

namespace swoop {

void PointCloud::reserve(std::size_t n) {
  points_m.reserve(n);
  colors_rgb.reserve(n);
  pixel_index.reserve(n);
}

void PointCloud::push_back_from(const PointCloud& other, std::size_t i) {
  points_m.push_back(other.points_m[i]);
  if (other.has_colors()) colors_rgb.push_back(other.colors_rgb[i]);
  if (other.has_pixels()) pixel_index.push_back(other.pixel_index[i]);
}

PointCloud select(const PointCloud& cloud, const std::vector<std::size_t>& indices) {
  PointCloud out;
  out.reserve(indices.size());
  for (std::size_t i : indices) out.push_back_from(cloud, i);
  return out;
}

Eigen::Vector3d centroid(const PointCloud& cloud) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : cloud.points_m) sum += p;
  return cloud.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(cloud.size()));
}

namespace {

// Two doubles in one register (GCC / Clang vector extension: SSE2, NEON).
using Pair = double __attribute__((vector_size(16)));
constexpr int kPairs = 6;  // 12 coordinates: four whole points

Pair pair_at(const double* c) {
  Pair p;
  std::memcpy(&p, c, sizeof p);
  return p;
}

}  // namespace

Bounds bounds(const PointCloud& cloud) {
  // The points read as one array of coordinates repeat x y z every three; taken
  // twelve at a time, each of twelve running minima and maxima sees one
  // coordinate only, and they are independent, so the loop runs at the rate of
  // its loads instead of waiting on one min after another. Folded to three after.
  const double* c = cloud.points_m.front().data();
  const std::size_t n = 3 * cloud.size();
  Pair lo[kPairs], hi[kPairs];
  for (int k = 0; k < kPairs; ++k) lo[k] = hi[k] = Pair{c[(2 * k) % 3], c[(2 * k + 1) % 3]};
  std::size_t i = 0;
  for (; i + 2 * kPairs <= n; i += 2 * kPairs) {
    for (int k = 0; k < kPairs; ++k) {
      const Pair p = pair_at(c + i + 2 * k);
      lo[k] = p < lo[k] ? p : lo[k];
      hi[k] = p > hi[k] ? p : hi[k];
    }
  }
  Bounds b{cloud.points_m.front(), cloud.points_m.front()};
  auto fold = [&b](std::size_t axis, double low, double high) {
    const auto a = static_cast<Eigen::Index>(axis);
    b.min_m[a] = std::min(b.min_m[a], low);
    b.max_m[a] = std::max(b.max_m[a], high);
  };
  for (int k = 0; k < 2 * kPairs; ++k) fold(static_cast<std::size_t>(k) % 3, lo[k / 2][k % 2], hi[k / 2][k % 2]);
  for (; i < n; ++i) fold(i % 3, c[i], c[i]);
  return b;
}

}  // namespace swoop
