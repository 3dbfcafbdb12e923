// The support planes of a hand-made scene: a floor 1 m below a level camera and a table top 0.4 m above it.

#include "segmentation/support_planes.h"

#include <gtest/gtest.h>

namespace swoop {
namespace {

// Exact depth (metres) of the floor y = 1 m and, where nearer, a table top y = 0.6 m spanning x in [-0.4, 0.4] m,
// z in [1.2, 1.6] m; no reading beyond 3 m.
cv::Mat floor_and_table(const RayTable& rays, const CameraIntrinsics& k) {
  cv::Mat depth(k.height_px, k.width_px, CV_32FC1, cv::Scalar(0));
  for (int v = 0; v < k.height_px; ++v) {
    for (int u = 0; u < k.width_px; ++u) {
      const Eigen::Vector3d ray = rays.point_m(v * k.width_px + u, 1.0);
      if (ray.y() <= 0.0) continue;
      float z = static_cast<float>(1.0 / ray.y());
      const double table_z = 0.6 / ray.y();
      if (table_z >= 1.2 && table_z <= 1.6 && std::abs(ray.x() * table_z) <= 0.4) z = static_cast<float>(table_z);
      depth.at<float>(v, u) = z <= 3.0f ? z : 0.0f;
    }
  }
  return depth;
}

TEST(SupportPlanes, TheFloorFirstThenTheTableTopParallelToIt) {
  const CameraIntrinsics k = d455_color_640x480();
  const RayTable rays(k);
  const std::vector<Plane> planes = find_support_planes(floor_and_table(rays, k), rays, GeometricSegmenterConfig{});
  ASSERT_EQ(planes.size(), 2u);
  EXPECT_FALSE(planes[0].raised);
  EXPECT_LT((planes[0].normal - Eigen::Vector3d(0, -1, 0)).norm(), 1e-3);  // towards the camera
  EXPECT_NEAR(planes[0].offset_m, 1.0, 1e-3);
  EXPECT_TRUE(planes[1].raised);
  EXPECT_LT((planes[1].normal - planes[0].normal).norm(), 1e-9);  // parallel to the floor
  EXPECT_NEAR(planes[1].offset_m, 0.6, 1e-3);
  EXPECT_TRUE(planes[1].supports({0.0, 0.6, 1.4}, 0.01));   // on the top
  EXPECT_FALSE(planes[1].supports({1.5, 0.6, 1.4}, 0.01));  // at its height, but beyond its edge
  EXPECT_TRUE(planes[0].supports({1.5, 1.005, 2.0}, 0.01));
}

TEST(SupportPlanes, NoDepthNoPlane) {
  const CameraIntrinsics k = d455_color_640x480();
  const RayTable rays(k);
  EXPECT_TRUE(find_support_planes(cv::Mat::zeros(k.height_px, k.width_px, CV_32FC1), rays, {}).empty());
}

}  // namespace
}  // namespace swoop
