#pragma once
// Assertions that our filters give Open3D 0.16's point sets on the same cloud.

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "cloud/radius_outlier_removal.h"
#include "cloud/voxel_downsample.h"
#include "reference/open3d_reference.h"

namespace swoop::test {

inline std::vector<Eigen::Vector3d> sorted_points(std::vector<Eigen::Vector3d> points) {
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  return points;
}

// Sorted centroids agree within 1e-6 m, point for point.
inline void expect_same_voxels(const PointCloud& cloud, double voxel_m) {
  const auto ours = sorted_points(VoxelDownsample(voxel_m).apply(cloud).points_m);
  const auto theirs = sorted_points(reference::voxel_downsample(cloud, voxel_m).points_m);
  ASSERT_EQ(ours.size(), theirs.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < ours.size(); ++i) worst = std::max(worst, (ours[i] - theirs[i]).norm());
  EXPECT_LT(worst, 1e-6);
}

// The definition itself, by brute force: at least k other points strictly within r.
inline std::vector<std::size_t> brute_force_radius_inliers(const PointCloud& cloud, int k, double radius_m) {
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    int others = 0;
    for (std::size_t j = 0; j < cloud.size(); ++j) {
      if (j != i && (cloud.points_m[i] - cloud.points_m[j]).squaredNorm() < radius_m * radius_m) ++others;
    }
    if (others >= k) kept.push_back(i);
  }
  return kept;
}

// Identical inlier index sets. Open3D 0.16's RemoveRadiusOutliers is not
// deterministic: on the same cloud, even on one thread, about one call in ten
// drops or keeps a point differently (seen on the pepper frame), and under load a
// run of calls can all be off. So ours must equal one of up to ten of its
// answers; when none matches, a cloud small enough to check by brute force
// passes only if ours is the definition's set (Open3D's disagreement is said).
inline void expect_same_inliers(const PointCloud& cloud, int k, double radius_m) {
  const auto ours = RadiusOutlierRemoval(k, radius_m).inliers(cloud);
  std::vector<std::size_t> theirs;
  for (int attempt = 0; attempt < 10; ++attempt) {
    theirs = reference::radius_inliers(cloud, k, radius_m);
    if (theirs == ours) return;
  }
  if (cloud.size() <= 20000) {
    EXPECT_EQ(ours, brute_force_radius_inliers(cloud, k, radius_m)) << "not the definition's inliers";
    std::cout << "note: Open3D's radius filter answered " << theirs.size() << " inliers, not the definition's "
              << ours.size() << ", in ten calls out of ten\n";
    return;
  }
  EXPECT_EQ(ours, theirs) << "differs from ten Open3D answers";
}

}  // namespace swoop::test
