#include <gtest/gtest.h>

#include "core/error.h"
#include "grasp/contact_pair.h"
#include "grasp/grasp_planner.h"
#include "grasp/mirror.h"
#include "grasp/slab.h"

namespace swoop {
namespace {

TEST(HalfTurn, RotatesAboutTheAxisThroughThePivot) {
  PointCloud cloud;
  cloud.points_m = {{2, 0, 0}, {1, 1, 5}};
  cloud.pixel_index = {4, 5};
  const PointCloud turned = rotated_half_turn(cloud, {1, 0, 0}, {0, 0, 2});
  EXPECT_NEAR((turned.points_m[0] - Eigen::Vector3d(0, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((turned.points_m[1] - Eigen::Vector3d(1, -1, 5)).norm(), 0.0, 1e-15);
  EXPECT_EQ(turned.pixel_index, (std::vector<std::int32_t>{-1, -1}));  // never seen
  EXPECT_THROW(rotated_half_turn(cloud, {0, 0, 0}, {0, 0, 0}), Error);
}

TEST(HalfTurn, FusedCloudKeepsTheCentroidAndDoublesThePoints) {
  PointCloud cloud;
  cloud.points_m = {{0.1, 0.0, 1.0}, {0.0, 0.2, 1.1}, {-0.1, 0.05, 0.9}};
  const Eigen::Vector3d c = centroid(cloud);
  const PointCloud fused = fuse_with_half_turn(cloud, c, {0.3, 1.0, 0.2});
  EXPECT_EQ(fused.size(), 6u);
  EXPECT_NEAR((centroid(fused) - c).norm(), 0.0, 1e-15);
}

TEST(Slab, KeepsPointsWithinHalfTheThickness) {
  PointCloud cloud;
  cloud.points_m = {{0, 0, 0}, {0, 0, 0.0124}, {0, 0, -0.0126}, {5, 5, 0.01}};
  const Slab slab{{0, 0, 0}, {0, 0, 1}, 0.025};
  EXPECT_EQ(points_in_slab(cloud, slab), (std::vector<std::size_t>{0, 1, 3}));
}

TEST(Contacts, ExtremesAlongTheClosingDirection) {
  PointCloud cloud;
  cloud.points_m = {{0, 0, 1}, {-0.03, 0.01, 1}, {0.04, -0.01, 1}, {0.01, 0, 1.2}};
  const auto pair = contacts_along_axis(cloud, {0, 1, 2, 3}, ClosingAxis{{0, 0, 1}, {1, 0, 0}});
  ASSERT_TRUE(pair);
  EXPECT_EQ(pair->first, 1u);
  EXPECT_EQ(pair->second, 2u);
  EXPECT_NEAR(pair->width_m, 0.07, 1e-15);  // along the closing direction, not the 3-D distance
  EXPECT_FALSE(contacts_along_axis(cloud, {0}, ClosingAxis{}));
}

TEST(Contacts, OriginalFarthestPairMaximisesDistancePlusDepthSquared) {
  // Every second candidate is searched: P, Q, R, S at indices 0, 2, 4, 6.
  // P-Q is the farthest pair (0.5 m, dz 0: score 0.5); R-S scores 0.45 + 0.45^2 = 0.6525.
  PointCloud cloud;
  cloud.points_m = {{0, 0, 1.0}, {9, 9, 9}, {0.5, 0, 1.0}, {-9, -9, -9}, {0.25, 0, 0.8}, {7, 7, 7}, {0.25, 0, 1.25}};
  const auto pair = contacts_original_farthest_pair(cloud, {0, 1, 2, 3, 4, 5, 6});
  ASSERT_TRUE(pair);
  EXPECT_EQ(pair->first, 4u);
  EXPECT_EQ(pair->second, 6u);
  EXPECT_NEAR(pair->width_m, 0.45, 1e-12);
  EXPECT_FALSE(contacts_original_farthest_pair(cloud, {0, 1}));
}

TEST(Contacts, ClosingDirectionAcrossAndAlongTheLineOfSight) {
  PrincipalAxes fused;
  fused.centroid_m = {0, 0, 2};                  // straight ahead
  fused.axes = Eigen::Matrix3d::Identity();      // columns: x is the largest axis
  fused.axes.col(0) = Eigen::Vector3d(0, 1, 0);  // an upright object (image down)
  fused.axes.col(1) = Eigen::Vector3d(1, 0, 0);
  fused.axes.col(2) = Eigen::Vector3d(0, 0, -1);
  const ClosingAxis across = line_of_sight_closing_axis(fused, true);
  const ClosingAxis along = line_of_sight_closing_axis(fused, false);
  EXPECT_NEAR(std::abs(across.direction.x()), 1.0, 1e-12);
  EXPECT_NEAR(along.direction.z(), 1.0, 1e-12);
  // Looking straight down the largest axis: close across the narrowest extent.
  fused.axes.col(0) = Eigen::Vector3d(0, 0, 1);
  fused.axes.col(2) = Eigen::Vector3d(0, 1, 0);
  EXPECT_NEAR(std::abs(line_of_sight_closing_axis(fused, true).direction.y()), 1.0, 1e-12);
}

TEST(GraspYaw, OriginalFormulaOnHandComputedPixels) {
  EXPECT_NEAR(original_grasp_yaw_deg({0, 0}, {0, 10}), 90.0, 1e-12);   // vertical pair
  EXPECT_NEAR(original_grasp_yaw_deg({10, 0}, {0, 10}), 45.0, 1e-12);  // atan(1) = 45, |45 - 90|
  EXPECT_NEAR(original_grasp_yaw_deg({10, 5}, {0, 5}), 0.0, 1e-12);    // horizontal: atan(+inf) = 90
  EXPECT_NEAR(original_grasp_yaw_deg({0, 5}, {10, 5}), 180.0, 1e-12);
  EXPECT_TRUE(std::isfinite(original_grasp_yaw_deg({3, 3}, {3, 3})));
}

TEST(ContactMethod, NamesRoundTrip) {
  for (ContactMethod m : {ContactMethod::across_line_of_sight, ContactMethod::along_line_of_sight,
                          ContactMethod::original_farthest_pair}) {
    EXPECT_EQ(kContactMethodNames.parse(kContactMethodNames.name(m)), m);
  }
  EXPECT_THROW(kContactMethodNames.parse("closest"), std::invalid_argument);
}

}  // namespace
}  // namespace swoop
