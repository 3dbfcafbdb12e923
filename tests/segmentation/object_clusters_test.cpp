// Which touching clusters are one object, on hand-made clusters and labels.

#include "segmentation/object_clusters.h"

#include <gtest/gtest.h>

namespace swoop {
namespace {

// A cluster over image columns [u0, u1], rows [v0, v1], spanning lo..hi in the floor's frame (z up).
Cluster cluster(int u0, int u1, int v0, int v1, Eigen::Vector3d lo, Eigen::Vector3d hi) {
  Cluster c;
  c.pixels = (u1 - u0 + 1) * (v1 - v0 + 1);
  c.min_u = u0, c.max_u = u1, c.min_v = v0, c.max_v = v1;
  c.lo = lo, c.hi = hi;
  return c;
}

TEST(ObjectClusters, AMugsInsideBehindItsWallIsOneObjectTwoBottlesSideBySideAreTwo) {
  const Cluster wall = cluster(100, 160, 120, 200, {0.00, 0.00, 0.0}, {0.08, 0.02, 0.10});
  const Cluster inside = cluster(105, 155, 100, 125, {0.01, 0.02, 0.03}, {0.07, 0.08, 0.10});
  EXPECT_TRUE(same_object(wall, inside, 0.01, 0.012));
  const Cluster left = cluster(100, 140, 100, 300, {0.00, 0.0, 0.0}, {0.07, 0.07, 0.25});
  const Cluster right = cluster(138, 180, 100, 300, {0.07, 0.0, 0.0}, {0.14, 0.07, 0.25});
  EXPECT_FALSE(same_object(left, right, 0.01, 0.012));  // three shared columns of forty
}

TEST(ObjectClusters, AnObjectOnAStandIsNotTheStand) {
  const Cluster stand = cluster(100, 180, 200, 300, {0.0, 0.0, 0.0}, {0.20, 0.20, 0.40});
  const Cluster bottle = cluster(120, 160, 100, 205, {0.05, 0.05, 0.43}, {0.12, 0.12, 0.68});
  EXPECT_FALSE(same_object(stand, bottle, 0.01, 0.012));  // 3 cm above its top: the removed support band
}

TEST(ObjectClusters, TouchingMeansWithinACutCreaseRightOrBelow) {
  cv::Mat labels(40, 60, CV_32SC1, cv::Scalar(-1));
  labels(cv::Rect(0, 0, 10, 10)).setTo(0);
  labels(cv::Rect(13, 0, 10, 10)).setTo(1);  // 3 px right of 0
  labels(cv::Rect(45, 0, 10, 10)).setTo(2);  // 22 px right of 1
  labels(cv::Rect(0, 14, 10, 10)).setTo(3);  // 4 px below 0
  const auto touching = touching_clusters(labels, 4);
  EXPECT_EQ(touching[0], (std::set<std::int32_t>{1, 3}));
  EXPECT_EQ(touching[1], (std::set<std::int32_t>{0}));
  EXPECT_TRUE(touching[2].empty());
}

TEST(ObjectClusters, TheLargerPartAbsorbsTheSmallerOneAndOwnsItsPixels) {
  // A mug from the front: its wall a U around the inside, seen through the rim.
  cv::Mat labels(300, 300, CV_32SC1, cv::Scalar(-1));
  labels(cv::Rect(100, 100, 61, 101)).setTo(0);
  labels(cv::Rect(105, 100, 51, 20)).setTo(1);
  const int wall_pixels = cv::countNonZero(labels == 0), inside_pixels = cv::countNonZero(labels == 1);
  std::vector<Cluster> clusters = {cluster(100, 160, 100, 200, {0.00, 0.00, 0.0}, {0.08, 0.02, 0.10}),
                                   cluster(105, 155, 100, 119, {0.01, 0.02, 0.03}, {0.07, 0.08, 0.10})};
  clusters[0].pixels = wall_pixels, clusters[1].pixels = inside_pixels;
  GeometricSegmenterConfig config;
  config.min_pixels = 100;
  const std::vector<std::int32_t> owner = merge_object_parts(clusters, labels, config);
  EXPECT_EQ(owner, (std::vector<std::int32_t>{0, 0}));
  EXPECT_EQ(clusters[1].merged_into, 0);
  EXPECT_EQ(clusters[0].pixels, 61 * 101);
  EXPECT_EQ(clusters[0].lo.y(), 0.0);
  EXPECT_EQ(clusters[0].hi.y(), 0.08);
}

}  // namespace
}  // namespace swoop
