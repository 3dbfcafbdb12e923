#include "cloud/point_cloud.h"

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

Bounds bounds(const PointCloud& cloud) {
  Bounds b{cloud.points_m.front(), cloud.points_m.front()};
  for (const auto& p : cloud.points_m) {
    b.min_m = b.min_m.cwiseMin(p);
    b.max_m = b.max_m.cwiseMax(p);
  }
  return b;
}

}  // namespace swoop
