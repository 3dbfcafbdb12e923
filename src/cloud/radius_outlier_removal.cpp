#include "cloud/radius_outlier_removal.h"

#include <algorithm>
#include <numeric>

#include "cloud/grid_key.h"
#include "core/error.h"

namespace swoop {

namespace {

// Points bucketed into cubic cells one radius wide, so every neighbour of a
// point lies in its own cell or one of the 26 around it.
class CellGrid {
 public:
  CellGrid(const PointCloud& cloud, double cell_m) : CellGrid(cloud, cell_m, bounds(cloud)) {}

  const Eigen::Vector3i& cell_of(std::size_t i) const { return cells_[i]; }

  // Calls visit(point) for the points of a cell until it returns false; returns false if stopped.
  template <class Visit>
  bool for_each_in(const Eigen::Vector3i& cell, Visit&& visit) const {
    const std::uint32_t slot = table_.find(cell);
    if (slot == detail::CellIndex::kNone) return true;
    for (std::uint32_t j = starts_[slot]; j < starts_[slot + 1]; ++j) {
      if (!visit(sorted_points_[j])) return false;
    }
    return true;
  }

 private:
  // One cell of margin keeps the neighbour cells of border points non-negative.
  CellGrid(const PointCloud& cloud, double cell_m, const Bounds& b)
      : cell_m_(cell_m), origin_(b.min_m - Eigen::Vector3d::Constant(cell_m)), table_(dims(b, cell_m), cloud.size()) {
    bucket(cloud);
  }

  static Eigen::Vector3i dims(const Bounds& b, double cell_m) {
    const Eigen::Vector3d extent = b.max_m - b.min_m + Eigen::Vector3d::Constant(cell_m);
    detail::require_grid_fits(extent, cell_m, "radius");
    return detail::grid_dims(extent, cell_m);
  }

  void bucket(const PointCloud& cloud) {
    std::vector<std::uint32_t> slot_of(cloud.size());
    std::vector<std::uint32_t> counts;
    cells_.resize(cloud.size());
    const detail::GridCells cell_of(origin_, cell_m_);
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      cells_[i] = cell_of(cloud.points_m[i]);
      bool inserted = false;
      slot_of[i] = table_.find_or_insert(cells_[i], static_cast<std::uint32_t>(counts.size()), inserted);
      if (inserted) counts.push_back(0);
      ++counts[slot_of[i]];
    }
    starts_.assign(counts.size() + 1, 0);
    std::partial_sum(counts.begin(), counts.end(), starts_.begin() + 1);
    std::vector<std::uint32_t> fill(starts_.begin(), starts_.end() - 1);
    sorted_points_.resize(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) sorted_points_[fill[slot_of[i]]++] = cloud.points_m[i];
  }

  double cell_m_;
  Eigen::Vector3d origin_;
  detail::CellIndex table_;
  std::vector<Eigen::Vector3i> cells_;
  std::vector<std::uint32_t> starts_;
  std::vector<Eigen::Vector3d> sorted_points_;
};

// Own cell first: for dense objects it usually settles the count on its own.
constexpr int kNeighbourOffsets[27][3] = {
    {0, 0, 0},   {-1, -1, -1}, {-1, -1, 0}, {-1, -1, 1}, {-1, 0, -1}, {-1, 0, 0}, {-1, 0, 1}, {-1, 1, -1}, {-1, 1, 0},
    {-1, 1, 1},  {0, -1, -1},  {0, -1, 0},  {0, -1, 1},  {0, 0, -1},  {0, 0, 1},  {0, 1, -1}, {0, 1, 0},   {0, 1, 1},
    {1, -1, -1}, {1, -1, 0},   {1, -1, 1},  {1, 0, -1},  {1, 0, 0},   {1, 0, 1},  {1, 1, -1}, {1, 1, 0},   {1, 1, 1}};

}  // namespace

RadiusOutlierRemoval::RadiusOutlierRemoval(int min_neighbours, double radius_m)
    : min_neighbours_(min_neighbours), radius_m_(radius_m) {
  if (min_neighbours < 1) throw Error(ErrorCode::invalid_argument, "radius filter needs min_neighbours >= 1");
  if (!(radius_m > 0.0) || !std::isfinite(radius_m)) {
    throw Error(ErrorCode::invalid_argument, "radius filter needs a positive radius");
  }
}

std::vector<std::size_t> RadiusOutlierRemoval::inliers(const PointCloud& cloud) const {
  std::vector<std::size_t> kept;
  if (cloud.empty()) return kept;
  const CellGrid grid(cloud, radius_m_);
  const double r2 = radius_m_ * radius_m_;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d& p = cloud.points_m[i];
    int count = 0;  // includes the point itself, as Open3D's does
    auto close_enough = [&](const Eigen::Vector3d& q) {
      const double dx = p.x() - q.x(), dy = p.y() - q.y(), dz = p.z() - q.z();
      if (dx * dx + dy * dy + dz * dz < r2) ++count;
      return count <= min_neighbours_;
    };
    for (const auto& offset : kNeighbourOffsets) {
      const Eigen::Vector3i cell = grid.cell_of(i) + Eigen::Vector3i(offset[0], offset[1], offset[2]);
      if (!grid.for_each_in(cell, close_enough)) break;
    }
    if (count > min_neighbours_) kept.push_back(i);
  }
  return kept;
}

PointCloud RadiusOutlierRemoval::apply(const PointCloud& cloud) const { return select(cloud, inliers(cloud)); }

}  // namespace swoop
