#include "sim/shapes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swoop {
namespace {

TEST(Shapes, CylinderSideHitAndNormalByHand) {
  const Frustum cylinder({1.0, 0.0}, 0.0, 0.2, 0.05, 0.05);
  const auto hit = cylinder.intersect({{0.0, 0.0, 0.1}, {1.0, 0.0, 0.0}});
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->t, 0.95, 1e-12);
  EXPECT_NEAR(hit->normal.x(), -1.0, 1e-12);
  EXPECT_FALSE(cylinder.intersect({{0.0, 0.0, 0.3}, {1.0, 0.0, 0.0}}).has_value());  // above it
  const auto top = cylinder.intersect({{1.0, 0.01, 1.0}, {0.0, 0.0, -1.0}});
  ASSERT_TRUE(top.has_value());
  EXPECT_NEAR(top->t, 0.8, 1e-12);
  EXPECT_NEAR(top->normal.z(), 1.0, 1e-12);
}

TEST(Shapes, ConeFrustumRadiusAtTheHitHeight) {
  // Radius 0.04 at z = 0 to 0.02 at z = 0.1: at z = 0.05 the radius is 0.03.
  const Frustum shoulder({0.0, 0.0}, 0.0, 0.1, 0.04, 0.02);
  const auto hit = shoulder.intersect({{-1.0, 0.0, 0.05}, {1.0, 0.0, 0.0}});
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->t, 1.0 - 0.03, 1e-12);
  // The side leans inwards: its outward normal points up as well as out, by atan(0.2).
  EXPECT_NEAR(std::atan2(hit->normal.z(), -hit->normal.x()), std::atan(0.2), 1e-9);
  EXPECT_TRUE(shoulder.contains({0.029, 0.0, 0.05}));
  EXPECT_FALSE(shoulder.contains({0.031, 0.0, 0.05}));
}

TEST(Shapes, RotatedEllipsoidAndBox) {
  const Eigen::Matrix3d quarter_turn = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Ellipsoid e({0, 0, 0}, {0.3, 0.1, 0.2}, quarter_turn);  // its long axis now along world y
  const auto along_y = e.intersect({{0, -1, 0}, {0, 1, 0}});
  ASSERT_TRUE(along_y.has_value());
  EXPECT_NEAR(along_y->t, 0.7, 1e-12);
  EXPECT_NEAR(e.bounds().max().x(), 0.1, 1e-12);
  const Box box({0, 0, 0.5}, {0.2, 0.4, 1.0}, M_PI / 2);  // 0.4 along x after the turn
  const auto hit = box.intersect({{-1, 0, 0.5}, {1, 0, 0}});
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->t, 0.8, 1e-12);
  EXPECT_NEAR(hit->normal.x(), -1.0, 1e-12);
  EXPECT_TRUE(box.contains({0.19, 0.09, 0.9}));
  EXPECT_FALSE(box.contains({0.19, 0.11, 0.9}));
}

// A unit cube from (0,0,0) to (1,1,1), outward-wound.
TriangleMesh unit_cube() {
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i < 8; ++i) v.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  const std::vector<Eigen::Vector3i> f{{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                       {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return TriangleMesh(v, f);
}

TEST(Shapes, MeshHitInsideAndVolumeCentroid) {
  const TriangleMesh cube = unit_cube();
  const auto hit = cube.intersect({{-1.0, 0.5, 0.5}, {1.0, 0.0, 0.0}});
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->t, 1.0, 1e-12);
  EXPECT_NEAR(hit->normal.x(), -1.0, 1e-12);
  EXPECT_TRUE(cube.contains({0.3, 0.6, 0.2}));
  EXPECT_FALSE(cube.contains({1.3, 0.6, 0.2}));
  EXPECT_TRUE(cube.volume_centroid().isApprox(Eigen::Vector3d(0.5, 0.5, 0.5), 1e-12));
}

TEST(Shapes, SlabIntervalOfABox) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(1, -1, -1), Eigen::Vector3d(2, 1, 1));
  const auto span = slab_interval({{0, 0, 0}, {1, 0, 0}}, box);
  ASSERT_TRUE(span.has_value());
  EXPECT_DOUBLE_EQ(span->first, 1.0);
  EXPECT_DOUBLE_EQ(span->second, 2.0);
  EXPECT_FALSE(slab_interval({{0, 0, 0}, {-1, 0, 0}}, box).has_value());
}

}  // namespace
}  // namespace swoop
