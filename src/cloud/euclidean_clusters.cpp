#include "cloud/euclidean_clusters.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/label_sets.h"

namespace swoop {

namespace {

std::uint64_t cell_key(const Eigen::Vector3d& p, double cell_m) {
  // 21 bits an axis, offset to be non-negative: +-10 km at 1 cm cells.
  const auto axis = [&](double v) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / cell_m)) + (1 << 20)) & 0x1FFFFF;
  };
  return axis(p.x()) << 42 | axis(p.y()) << 21 | axis(p.z());
}

}  // namespace

std::size_t EuclideanClusters::largest() const {
  return static_cast<std::size_t>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
}

EuclideanClusters euclidean_clusters(const PointCloud& cloud, double link_m) {
  std::unordered_map<std::uint64_t, std::vector<std::int32_t>> cells;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    cells[cell_key(cloud.points_m[i], link_m)].push_back(static_cast<std::int32_t>(i));
  }
  LabelSets sets;
  for (std::size_t i = 0; i < cloud.size(); ++i) sets.add();
  const double link2 = link_m * link_m;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d& p = cloud.points_m[i];
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const auto found = cells.find(cell_key(p + link_m * Eigen::Vector3d(dx, dy, dz), link_m));
          if (found == cells.end()) continue;
          for (std::int32_t j : found->second) {
            if ((cloud.points_m[static_cast<std::size_t>(j)] - p).squaredNorm() < link2) {
              sets.join(static_cast<std::int32_t>(i), j);
            }
          }
        }
      }
    }
  }
  EuclideanClusters out;
  std::vector<int> compact(cloud.size(), -1);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    int& id = compact[static_cast<std::size_t>(sets.find(static_cast<std::int32_t>(i)))];
    if (id < 0) {
      id = static_cast<int>(out.sizes.size());
      out.sizes.push_back(0);
    }
    out.label.push_back(id);
    ++out.sizes[static_cast<std::size_t>(id)];
  }
  return out;
}

PointCloud cluster_points(const PointCloud& cloud, const EuclideanClusters& clusters, std::size_t label) {
  std::vector<std::size_t> members;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (clusters.label[i] == static_cast<int>(label)) members.push_back(i);
  }
  return select(cloud, members);
}

}  // namespace swoop
