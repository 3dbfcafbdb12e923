#include "cloud/euclidean_clusters.h"

#include <gtest/gtest.h>

namespace swoop {
namespace {

PointCloud cloud_of(const std::vector<Eigen::Vector3d>& points) {
  PointCloud c;
  c.points_m = points;
  return c;
}

// Hand-computed: a chain of points 2 cm apart is one piece at a 3 cm link; a point 4 cm past its end is another,
// and joins at a 5 cm link.
TEST(EuclideanClusters, PointsJoinThroughChainsCloserThanTheLink) {
  const PointCloud c = cloud_of({{0, 0, 1}, {0.02, 0, 1}, {0.04, 0, 1}, {0.06, 0, 1}, {0.10, 0, 1}});
  const EuclideanClusters at3 = euclidean_clusters(c, 0.03);
  EXPECT_EQ(at3.label, (std::vector<int>{0, 0, 0, 0, 1}));
  EXPECT_EQ(at3.sizes, (std::vector<std::size_t>{4, 1}));
  EXPECT_EQ(at3.largest(), 0u);
  EXPECT_EQ(euclidean_clusters(c, 0.05).sizes, (std::vector<std::size_t>{5}));
}

TEST(EuclideanClusters, NeighboursAcrossCellBordersAndNegativeCoordinatesJoin) {
  // 1 cm apart across the cell border at 0 (cells of 3 cm): joined; and across the sign change.
  const PointCloud c = cloud_of({{-0.005, -0.005, -0.005}, {0.005, 0.005, 0.005}, {0.5, 0.5, 0.5}});
  const EuclideanClusters pieces = euclidean_clusters(c, 0.03);
  EXPECT_EQ(pieces.label, (std::vector<int>{0, 0, 1}));
  const PointCloud far = cluster_points(c, pieces, 1);
  ASSERT_EQ(far.size(), 1u);
  EXPECT_EQ(far.points_m[0], Eigen::Vector3d(0.5, 0.5, 0.5));
}

}  // namespace
}  // namespace swoop
