#include "cloud/voxel_downsample.h"

#include <cmath>

#include "cloud/grid_key.h"
#include "core/error.h"

namespace swoop {

namespace {

struct VoxelSum {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d color = Eigen::Vector3d::Zero();
  std::int32_t first_pixel = -1;
  int count = 0;
};

}  // namespace

VoxelDownsample::VoxelDownsample(double voxel_size_m) : voxel_size_m_(voxel_size_m) {
  if (!(voxel_size_m > 0.0) || !std::isfinite(voxel_size_m)) {
    throw Error(ErrorCode::invalid_argument, "voxel size must be positive, got " + std::to_string(voxel_size_m));
  }
}

PointCloud VoxelDownsample::apply(const PointCloud& cloud) const {
  if (cloud.empty()) return {};
  const auto [min_bound, max_bound] = bounds(cloud);
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(voxel_size_m_ * 0.5);
  const Eigen::Vector3d origin = min_bound - half;
  detail::require_grid_fits(max_bound + half - origin, voxel_size_m_, "voxel size");

  // At most one voxel per point.
  detail::CellIndex index(detail::grid_dims(max_bound - origin, voxel_size_m_), cloud.size());
  const detail::GridCells cell_of(origin, voxel_size_m_);
  std::vector<VoxelSum> sums;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3i cell = cell_of(cloud.points_m[i]);
    bool inserted = false;
    const std::uint32_t slot = index.find_or_insert(cell, static_cast<std::uint32_t>(sums.size()), inserted);
    if (inserted) sums.emplace_back();
    VoxelSum& sum = sums[slot];
    sum.point += cloud.points_m[i];
    if (cloud.has_colors()) sum.color += cloud.colors_rgb[i].cast<double>();
    if (sum.count++ == 0 && cloud.has_pixels()) sum.first_pixel = cloud.pixel_index[i];
  }

  PointCloud out;
  out.reserve(sums.size());
  for (const VoxelSum& sum : sums) {
    const double n = sum.count;
    out.points_m.push_back(sum.point / n);
    if (cloud.has_colors()) out.colors_rgb.push_back((sum.color / n).cast<float>());
    if (cloud.has_pixels()) out.pixel_index.push_back(sum.first_pixel);
  }
  return out;
}

}  // namespace swoop
