#include "sim/synthetic_scene.h"

#include <gtest/gtest.h>

#include "cloud/rgbd_to_cloud.h"

namespace swoop {
namespace {

TEST(SyntheticScene, BottleIsSeenWhereTheGeometrySaysItIs) {
  const SyntheticFrame f = render_bottle_scene();
  ASSERT_EQ(f.depth.type(), CV_16UC1);
  const int bottle_pixels = cv::countNonZero(f.mask);
  EXPECT_GT(bottle_pixels, 500);
  EXPECT_LT(bottle_pixels, 5000);
  // Every seen bottle point lies on the cylinder's surface (within the 1 mm depth quantum).
  const PointCloud cloud = MaskedCloudBuilder(f.intrinsics).build(f.depth, f.mask);
  const T_world_camera T_world_cam = world_from_camera(f.pose, CameraMounting{}, PoseConvention{});
  const Eigen::Vector3d axis = f.bottle_center_world.metres;
  for (const auto& p : cloud.points_m) {
    const Eigen::Vector3d w = (T_world_cam * Position<CameraFrame>{p}).metres;
    const double radial = (w.head<2>() - axis.head<2>()).norm();
    const bool on_side = std::abs(radial - 0.035) < 0.003;
    const bool on_top = std::abs(w.z() - 0.22) < 0.003 && radial <= 0.036;
    EXPECT_TRUE(on_side || on_top) << w.transpose();
  }
}

TEST(SyntheticScene, FloorDepthMatchesTheCameraHeight) {
  const SyntheticFrame f = render_bottle_scene();
  const T_world_camera T_world_cam = world_from_camera(f.pose, CameraMounting{}, PoseConvention{});
  const int u = 320, v = 460;  // low in the image: floor
  ASSERT_EQ(f.mask.at<uchar>(v, u), 0);
  const double z = f.depth.at<std::uint16_t>(v, u) * f.intrinsics.depth_scale_m_per_unit;
  const Eigen::Vector3d w = (T_world_cam * Position<CameraFrame>{deproject(f.intrinsics, {u, v}, z)}).metres;
  EXPECT_NEAR(w.z(), 0.0, 0.002);
}

TEST(SyntheticScene, NoiseIsSeededAndDeterministic) {
  SyntheticSceneConfig config;
  config.depth_noise_m = 0.002;
  const SyntheticFrame a = render_bottle_scene(config);
  const SyntheticFrame b = render_bottle_scene(config);
  EXPECT_EQ(cv::countNonZero(a.depth != b.depth), 0);
  config.seed = 2;
  EXPECT_GT(cv::countNonZero(render_bottle_scene(config).depth != a.depth), 1000);
}

}  // namespace
}  // namespace swoop
