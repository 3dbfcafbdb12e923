#include "cloud/principal_axes.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "cloud/cloud_pipeline.h"
#include "core/error.h"
#include "support/test_data.h"

namespace swoop {
namespace {

// A solid grid box 0.20 x 0.10 x 0.04 m centred on `center`, rotated by `rotation`.
PointCloud grid_box(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& center) {
  PointCloud cloud;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 10; ++j)
      for (int k = 0; k <= 4; ++k) {
        const Eigen::Vector3d local(i * 0.01 - 0.10, j * 0.01 - 0.05, k * 0.01 - 0.02);
        cloud.points_m.push_back(center + rotation * local);
      }
  return cloud;
}

TEST(PrincipalAxes, AxisAlignedBoxHasItsEdgesAsAxes) {
  const PrincipalAxes axes = principal_axes(grid_box(Eigen::Matrix3d::Identity(), {0.1, 0.2, 1.0}));
  EXPECT_NEAR(axes.extents_m[0], 0.20, 1e-12);
  EXPECT_NEAR(axes.extents_m[1], 0.10, 1e-12);
  EXPECT_NEAR(axes.extents_m[2], 0.04, 1e-12);
  EXPECT_NEAR(axes.largest_axis().x(), 1.0, 1e-12);  // sign: largest component positive
  EXPECT_NEAR(std::abs(axes.axes.col(1).y()), 1.0, 1e-12);
  EXPECT_NEAR((axes.centroid_m - Eigen::Vector3d(0.1, 0.2, 1.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((axes.box_center_m - Eigen::Vector3d(0.1, 0.2, 1.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(axes.axes.determinant(), 1.0, 1e-12);
}

TEST(PrincipalAxes, RotatedBoxRecoversTheRotation) {
  const Eigen::Matrix3d r =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  const PrincipalAxes axes = principal_axes(grid_box(r, {0, 0, 1}));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(std::abs(axes.axes.col(i).dot(r.col(i))), 1.0, 1e-9) << "axis " << i;
  }
  EXPECT_NEAR(axes.extents_m[0], 0.20, 1e-9);
}

TEST(PrincipalAxes, EmptyCloudIsAnError) { EXPECT_THROW(principal_axes(PointCloud{}), Error); }

TEST(CloudStage, EitherFilterOrderRunsAndCountsEachStep) {
  const PointCloud cloud = test::random_cloud(4000, 5, 0.15);
  CloudStageConfig config;
  const CloudStageResult vr = filter_cloud(cloud, config);
  config.order = FilterOrder::radius_then_voxel;
  const CloudStageResult rv = filter_cloud(cloud, config);
  EXPECT_EQ(vr.points_masked, 4000u);
  EXPECT_EQ(vr.points_after_radius, vr.cloud.size());
  EXPECT_LE(vr.points_after_radius, vr.points_after_voxel);
  EXPECT_EQ(rv.points_after_voxel, rv.cloud.size());
  EXPECT_LE(rv.points_after_voxel, rv.points_after_radius);
  EXPECT_LT(rv.points_after_radius, 4000u);  // the far outliers go
  EXPECT_EQ(kFilterOrderNames.parse(kFilterOrderNames.name(FilterOrder::radius_then_voxel)),
            FilterOrder::radius_then_voxel);
  EXPECT_THROW(kFilterOrderNames.parse("sideways"), std::invalid_argument);
}

}  // namespace
}  // namespace swoop
