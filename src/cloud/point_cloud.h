#pragma once
// A point cloud as plain data: positions, and optionally colour and the image
// pixel each point came from, so results can be drawn back onto the image.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace swoop {

struct PointCloud {
  std::vector<Eigen::Vector3d> points_m;
  std::vector<Eigen::Vector3f> colors_rgb;  // each channel in [0, 1]; empty or one per point
  std::vector<std::int32_t> pixel_index;    // v * width + u; empty or one per point

  std::size_t size() const { return points_m.size(); }
  bool empty() const { return points_m.empty(); }
  bool has_colors() const { return !colors_rgb.empty(); }
  bool has_pixels() const { return !pixel_index.empty(); }
  void reserve(std::size_t n);
  // Appends point `i` of `other`, with whatever attributes both clouds carry.
  void push_back_from(const PointCloud& other, std::size_t i);
};

// The points whose indices are given, in that order, with their attributes.
PointCloud select(const PointCloud& cloud, const std::vector<std::size_t>& indices);

Eigen::Vector3d centroid(const PointCloud& cloud);

struct Bounds {
  Eigen::Vector3d min_m;
  Eigen::Vector3d max_m;
};
// Axis-aligned bounds of a non-empty cloud.
Bounds bounds(const PointCloud& cloud);

}  // namespace swoop
