#include "cloud/voxel_downsample.h"

#include <cmath>

#include "cloud/grid_key.h"
#include "core/cpu_dispatch.h"
#include "core/error.h"

namespace swoop {

namespace {

struct VoxelSum {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d color = Eigen::Vector3d::Zero();
  std::int32_t first_pixel = -1;
  int count = 0;
};

// Every point's cell, in a pass of its own that the compiler vectorises (with
// AVX2 where the CPU has it): its three divisions per point are most of its cost.
SWOOP_AVX2_CLONE std::vector<std::uint64_t> cells_of(const PointCloud& cloud, const detail::GridCells& cell_of) {
  std::vector<std::uint64_t> cells(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) cells[i] = detail::pack(cell_of(cloud.points_m[i]));
  return cells;
}

// Adds points [begin, end), which share the voxel of `sum`, one by one in
// input order as Open3D does (so the centroids are bit for bit its own), with
// the running sums held in registers for the run.
void add_run(VoxelSum& sum, const PointCloud& cloud, std::size_t begin, std::size_t end) {
  if (sum.count == 0 && cloud.has_pixels()) sum.first_pixel = cloud.pixel_index[begin];
  sum.count += static_cast<int>(end - begin);
  Eigen::Vector3d point = sum.point;
  for (std::size_t i = begin; i < end; ++i) point += cloud.points_m[i];
  sum.point = point;
  if (!cloud.has_colors()) return;
  Eigen::Vector3d color = sum.color;
  for (std::size_t i = begin; i < end; ++i) color += cloud.colors_rgb[i].cast<double>();
  sum.color = color;
}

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

  // At most one voxel per point. Neighbouring pixels mostly share a voxel, so
  // the input is taken in runs of points in one voxel: one look-up, one load
  // and one store of the voxel's sums per run instead of per point.
  detail::CellIndex index(detail::grid_dims(max_bound - origin, voxel_size_m_), cloud.size());
  const std::vector<std::uint64_t> cells = cells_of(cloud, detail::GridCells(origin, voxel_size_m_));
  std::vector<VoxelSum> sums;
  for (std::size_t begin = 0, end = 0; begin < cells.size(); begin = end) {
    end = begin + 1;
    while (end < cells.size() && cells[end] == cells[begin]) ++end;
    bool inserted = false;
    const std::uint32_t slot = index.find_or_insert(cells[begin], static_cast<std::uint32_t>(sums.size()), inserted);
    if (inserted) sums.emplace_back();
    add_run(sums[slot], cloud, begin, end);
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
