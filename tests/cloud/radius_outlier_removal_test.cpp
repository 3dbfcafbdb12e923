#include "cloud/radius_outlier_removal.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "support/open3d_equivalence.h"
#include "support/test_data.h"

namespace swoop {
namespace {

using test::expect_same_inliers;

TEST(RadiusOutlierRemoval, KeepsPointsWithAtLeastKNeighbours) {
  // Points 0..3 on a line 1 cm apart; point 4 far away. Radius 1.5 cm, k = 2:
  // the inner points 1 and 2 have two neighbours each, the ends only one.
  PointCloud cloud;
  cloud.points_m = {{0, 0, 1}, {0.01, 0, 1}, {0.02, 0, 1}, {0.03, 0, 1}, {1, 1, 1}};
  EXPECT_EQ(RadiusOutlierRemoval(2, 0.015).inliers(cloud), (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(RadiusOutlierRemoval(1, 0.015).inliers(cloud), (std::vector<std::size_t>{0, 1, 2, 3}));
}

TEST(RadiusOutlierRemoval, NeighboursMustBeStrictlyInsideTheRadius) {
  PointCloud cloud;
  cloud.points_m = {{0, 0, 0}, {0.5, 0, 0}};  // exactly 0.5 apart: representable, squared exactly
  EXPECT_TRUE(RadiusOutlierRemoval(1, 0.5).inliers(cloud).empty());
  EXPECT_EQ(RadiusOutlierRemoval(1, 0.5000001).inliers(cloud).size(), 2u);
}

TEST(RadiusOutlierRemoval, DuplicatePointsCountAsNeighbours) {
  PointCloud cloud;
  cloud.points_m.assign(17, Eigen::Vector3d(0.1, 0.2, 0.3));
  cloud.points_m.emplace_back(0.1, 0.2, 0.5);
  EXPECT_EQ(RadiusOutlierRemoval(16, 0.05).inliers(cloud).size(), 17u);
  expect_same_inliers(cloud, 16, 0.05);
}

TEST(RadiusOutlierRemoval, ApplyKeepsAttributes) {
  PointCloud cloud;
  cloud.points_m = {{0, 0, 1}, {0.01, 0, 1}, {5, 5, 5}};
  cloud.colors_rgb = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  cloud.pixel_index = {3, 4, 5};
  const PointCloud out = RadiusOutlierRemoval(1, 0.05).apply(cloud);
  EXPECT_EQ(out.pixel_index, (std::vector<std::int32_t>{3, 4}));
  EXPECT_EQ(out.colors_rgb.size(), 2u);
}

TEST(RadiusOutlierRemoval, RejectsBadParameters) {
  EXPECT_THROW(RadiusOutlierRemoval(0, 0.05), Error);
  EXPECT_THROW(RadiusOutlierRemoval(16, 0.0), Error);
  EXPECT_TRUE(RadiusOutlierRemoval(16, 0.05).inliers(PointCloud{}).empty());
}

TEST(RadiusOutlierRemoval, MatchesTheDefinitionByBruteForce) {
  for (std::uint32_t seed : {7u, 8u}) {
    const PointCloud cloud = test::random_cloud(2000, seed, 0.2);
    for (int k : {1, 5, 16}) {
      EXPECT_EQ(RadiusOutlierRemoval(k, 0.02).inliers(cloud), test::brute_force_radius_inliers(cloud, k, 0.02));
    }
  }
}

class RadiusMatchesOpen3D : public ::testing::TestWithParam<std::tuple<int, int, double>> {};

TEST_P(RadiusMatchesOpen3D, OnRandomClouds) {
  const auto [seed, k, radius] = GetParam();
  expect_same_inliers(test::random_cloud(6000, static_cast<std::uint32_t>(seed)), k, radius);
}

INSTANTIATE_TEST_SUITE_P(Seeds, RadiusMatchesOpen3D,
                         ::testing::Combine(::testing::Values(1, 2, 3), ::testing::Values(1, 16, 40),
                                            ::testing::Values(0.01, 0.02, 0.05)));

}  // namespace
}  // namespace swoop
