#include "cloud/voxel_downsample.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "support/open3d_equivalence.h"
#include "support/test_data.h"

namespace swoop {
namespace {

TEST(VoxelDownsample, HandComputedGrid) {
  // Origin = min bound - half a voxel = -0.005: x = 0 and 0.004 share voxel 0, 0.012 is in voxel 1.
  PointCloud cloud;
  cloud.points_m = {{0, 0, 0}, {0.004, 0, 0}, {0.012, 0, 0}};
  cloud.colors_rgb = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  cloud.pixel_index = {7, 8, 9};
  const PointCloud out = VoxelDownsample(0.01).apply(cloud);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out.points_m[0].x(), 0.002, 1e-15);
  EXPECT_NEAR(out.points_m[1].x(), 0.012, 1e-15);
  EXPECT_FLOAT_EQ(out.colors_rgb[0].x(), 0.5f);
  EXPECT_FLOAT_EQ(out.colors_rgb[0].y(), 0.5f);
  EXPECT_EQ(out.pixel_index, (std::vector<std::int32_t>{7, 9}));  // first point of each voxel
}

TEST(VoxelDownsample, OutputOrderIsFirstOccupancyAndDeterministic) {
  const PointCloud cloud = test::random_cloud(5000, 3);
  const PointCloud a = VoxelDownsample(0.02).apply(cloud);
  const PointCloud b = VoxelDownsample(0.02).apply(cloud);
  EXPECT_EQ(a.points_m, b.points_m);
  EXPECT_EQ(a.points_m.front(), cloud.points_m.front());  // the first point's voxel comes first
}

TEST(VoxelDownsample, RejectsBadSizes) {
  EXPECT_THROW(VoxelDownsample(0.0), Error);
  EXPECT_THROW(VoxelDownsample(-1.0), Error);
  PointCloud huge;
  huge.points_m = {{0, 0, 0}, {1e6, 0, 0}};
  EXPECT_THROW(VoxelDownsample(1e-3).apply(huge), Error);
  EXPECT_TRUE(VoxelDownsample(0.01).apply(PointCloud{}).empty());
}

// A cloud in scan order, as a masked frame gives it: long runs of points in one
// voxel, and voxels entered again on later rows. The sums are Open3D's, in its
// order, so the centroids are its own to the last bit.
TEST(VoxelDownsample, CentroidsOfRunsInScanOrderAreOpen3DsBitForBit) {
  PointCloud cloud;
  for (int row = 0; row < 40; ++row) {
    for (int col = 0; col < 200; ++col)
      cloud.points_m.emplace_back(col * 0.0007, row * 0.0011, 0.5 + 0.0001 * (col % 7));
  }
  const auto ours = test::sorted_points(VoxelDownsample(0.01).apply(cloud).points_m);
  const auto theirs = test::sorted_points(reference::voxel_downsample(cloud, 0.01).points_m);
  EXPECT_EQ(ours, theirs);
}

class VoxelMatchesOpen3D : public ::testing::TestWithParam<std::tuple<int, double>> {};

TEST_P(VoxelMatchesOpen3D, OnRandomClouds) {
  const auto [seed, voxel] = GetParam();
  test::expect_same_voxels(test::random_cloud(20000, static_cast<std::uint32_t>(seed)), voxel);
}

INSTANTIATE_TEST_SUITE_P(Seeds, VoxelMatchesOpen3D,
                         ::testing::Combine(::testing::Values(1, 2, 3), ::testing::Values(0.005, 0.01, 0.037)));

}  // namespace
}  // namespace swoop
