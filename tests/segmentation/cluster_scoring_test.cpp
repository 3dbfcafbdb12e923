// Scoring and keeping clusters: the size prior's curve, extents robust to flying pixels, names by size, and the
// clusters the config drops.

#include "segmentation/cluster_scoring.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swoop {
namespace {

TEST(ClusterScoring, SizeMatchIsAGaussianInTheLogOfTheRatio) {
  EXPECT_DOUBLE_EQ(size_match(0.2, 0.2), 1.0);
  const double expected = std::exp(-0.5 * std::pow(std::log(1.2) / 0.2, 2));  // 20 % too long
  EXPECT_NEAR(size_match(0.24, 0.2), expected, 1e-12);
  EXPECT_NEAR(size_match(0.2 / 1.2, 0.2), expected, 1e-12);  // as much too short
}

TEST(ClusterScoring, ExtentsIgnoreAFewFlyingPixels) {
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 1000; ++i) {  // a 7 x 7 x 20 cm column, evenly filled
    points.emplace_back(0.07f * static_cast<float>(i % 10) / 9, 0.07f * static_cast<float>(i / 10 % 10) / 9,
                        0.2f * static_cast<float>(i / 100) / 9);
  }
  for (int i = 0; i < 10; ++i) points.emplace_back(0.0f, 0.0f, 2.0f);  // 1 %: flying pixels 2 m up
  const Eigen::Vector3d e = robust_extents(points);
  EXPECT_NEAR(e[2], 0.2, 0.03);
  EXPECT_NEAR(e[0], 0.07, 0.015);
}

TEST(ClusterScoring, NamesBySize) {
  EXPECT_EQ(size_class(0.10), "small_object");
  EXPECT_EQ(size_class(0.25), "object");
  EXPECT_EQ(size_class(0.40), "large_object");
}

Cluster bottle_at(int u0, int v0) {
  Cluster c;
  c.min_u = u0, c.max_u = u0 + 39, c.min_v = v0, c.max_v = v0 + 119;
  c.pixels = 40 * 120 * 3 / 4;
  c.lo = {0.0, 0.0, 0.0}, c.hi = {0.07, 0.07, 0.22};
  c.depth_samples = {1.2f, 1.0f, 1.1f};
  return c;
}

TEST(ClusterScoring, AKeptClusterIsAnInstanceScoredByItsFill) {
  Cluster c = bottle_at(100, 100);
  const auto inst = instance_of(c, {}, {640, 480}, GeometricSegmenterConfig{});
  ASSERT_TRUE(inst.has_value());
  EXPECT_EQ(inst->class_name, "object");
  EXPECT_FLOAT_EQ(inst->score, 0.75f);
  EXPECT_EQ(inst->box_px, cv::Rect(100, 100, 40, 120));
  EXPECT_NEAR(inst->median_depth_m, 1.1, 1e-6);
}

TEST(ClusterScoring, BorderTinyAndOversizedClustersAndSupportBodiesAreDropped) {
  const GeometricSegmenterConfig config;
  Cluster on_border = bottle_at(0, 100);
  EXPECT_FALSE(instance_of(on_border, {}, {640, 480}, config).has_value());
  Cluster tiny = bottle_at(100, 100);
  tiny.pixels = config.min_pixels - 1;
  EXPECT_FALSE(instance_of(tiny, {}, {640, 480}, config).has_value());
  Cluster huge = bottle_at(100, 100);
  huge.hi.z() = 1.0;
  EXPECT_FALSE(instance_of(huge, {}, {640, 480}, config).has_value());
  // The legs of a table whose top (a raised surface 0.22 m above the floor, 0.1 m across) they reach.
  Plane floor{Eigen::Vector3d(0, -1, 0), 1.0};
  Plane top = floor;
  top.offset_m = 0.78, top.raised = true, top.radius_m = 0.05;
  Cluster legs = bottle_at(100, 100);
  legs.lo.z() = -1.0, legs.hi.z() = -0.78;
  EXPECT_TRUE(holds_up_a_surface(legs, {floor, top}, config.plane_threshold_m));
  EXPECT_FALSE(instance_of(legs, {floor, top}, {640, 480}, config).has_value());
}

}  // namespace
}  // namespace swoop
