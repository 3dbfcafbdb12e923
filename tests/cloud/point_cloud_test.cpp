#include "cloud/point_cloud.h"

#include <gtest/gtest.h>

#include <random>

namespace swoop {
namespace {

// Every size up to a few blocks of the vectorised loop and its tails, with the
// extremes of each axis at random places.
TEST(Bounds, AreTheSmallestAndLargestOfEachAxisForEverySize) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coordinate(-5.0, 5.0);
  for (std::size_t n = 1; n <= 40; ++n) {
    SCOPED_TRACE(std::to_string(n) + " points");
    PointCloud cloud;
    for (std::size_t i = 0; i < n; ++i) cloud.points_m.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng));
    Eigen::Vector3d lo = cloud.points_m.front(), hi = lo;
    for (const auto& p : cloud.points_m) {
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], p[a]);
        hi[a] = std::max(hi[a], p[a]);
      }
    }
    const Bounds b = bounds(cloud);
    EXPECT_EQ(b.min_m, lo);
    EXPECT_EQ(b.max_m, hi);
  }
}

TEST(Bounds, OfOnePointAndOfAHandMadeCloud) {
  PointCloud one;
  one.points_m = {{1, -2, 3}};
  EXPECT_EQ(bounds(one).min_m, Eigen::Vector3d(1, -2, 3));
  EXPECT_EQ(bounds(one).max_m, Eigen::Vector3d(1, -2, 3));
  PointCloud cloud;
  cloud.points_m = {{0, 0, 0}, {1, -1, 2}, {-3, 4, 0.5}, {0.5, 0.5, -7}, {2, 0, 0}};
  EXPECT_EQ(bounds(cloud).min_m, Eigen::Vector3d(-3, -1, -7));
  EXPECT_EQ(bounds(cloud).max_m, Eigen::Vector3d(2, 4, 2));
}

}  // namespace
}  // namespace swoop
