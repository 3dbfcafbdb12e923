// On every frame in ../shared/data: our voxel and radius filters give Open3D's point sets.

#include <gtest/gtest.h>

#include "cloud/rgbd_to_cloud.h"
#include "cloud/voxel_downsample.h"
#include "io/cloud_io.h"
#include "io/real_data.h"
#include "support/open3d_equivalence.h"
#include "support/test_data.h"

namespace swoop {
namespace {

using test::expect_same_inliers;
using test::expect_same_voxels;

PointCloud frame_cloud(const RealFrameFiles& files) {
  const RealFrame frame = load_real_frame(files);
  return MaskedCloudBuilder(files.intrinsics).build(frame.depth, frame.mask, frame.color_bgr);
}

TEST(RealDataEquivalence, VoxelThenRadiusOnEveryFrame) {
  SWOOP_SKIP_WITHOUT_DATA();
  const auto frames = real_rgbd_frames(test::data_dir());
  ASSERT_GE(frames.size(), 10u);
  for (const RealFrameFiles& files : frames) {
    SCOPED_TRACE(files.name);
    const PointCloud cloud = frame_cloud(files);
    expect_same_voxels(cloud, 0.01);
    expect_same_inliers(VoxelDownsample(0.01).apply(cloud), 16, 0.05);
  }
}

TEST(RealDataEquivalence, RadiusThenVoxelOnEveryMaskedFrame) {
  SWOOP_SKIP_WITHOUT_DATA();
  for (const RealFrameFiles& files : real_masked_frames(test::data_dir())) {
    SCOPED_TRACE(files.name);
    const PointCloud cloud = frame_cloud(files);
    expect_same_inliers(cloud, 16, 0.05);
    expect_same_voxels(cloud, 0.01);
  }
}

TEST(RealDataEquivalence, OnEveryCloudFile) {
  SWOOP_SKIP_WITHOUT_DATA();
  const auto clouds = real_clouds(test::data_dir());
  ASSERT_GE(clouds.size(), 10u);
  for (const RealCloudFile& file : clouds) {
    SCOPED_TRACE(file.name);
    const PointCloud cloud = read_point_cloud(file.path, file.flipped_axes);
    expect_same_voxels(cloud, 0.01);
    expect_same_inliers(cloud.size() > 50000 ? VoxelDownsample(0.01).apply(cloud) : cloud, 16, 0.05);
  }
}

}  // namespace
}  // namespace swoop
