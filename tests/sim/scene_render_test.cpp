#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgproc.hpp>

#include "segmentation/instance.h"
#include "sim/mask_model.h"
#include "sim/renderer.h"
#include "sim/scene.h"
#include "sim/sensor_model.h"
#include "support/test_data.h"

namespace swoop {
namespace {

TEST(SceneObjects, BottleVolumeCentroidMatchesTheHandComputedOne) {
  // Body: cylinder r 3.5 cm, 15 cm; shoulder: frustum 3.5 -> 1.3 cm over 4 cm; neck: 1.3 cm, 3 cm.
  const double r = 0.035, rn = 0.013;
  const double v_body = M_PI * r * r * 0.15, z_body = 0.075;
  const double v_shoulder = M_PI * 0.04 / 3 * (r * r + r * rn + rn * rn);
  const double z_shoulder = 0.15 + 0.04 * (r * r + 2 * r * rn + 3 * rn * rn) / (4 * (r * r + r * rn + rn * rn));
  const double v_neck = M_PI * rn * rn * 0.03, z_neck = 0.19 + 0.015;
  const double z = (v_body * z_body + v_shoulder * z_shoulder + v_neck * z_neck) / (v_body + v_shoulder + v_neck);
  const SceneObject bottle = make_bottle({0.5, -0.2}, 0.0);
  EXPECT_NEAR(bottle.centre_world.metres.z(), z, 0.001);
  EXPECT_NEAR(bottle.centre_world.metres.x(), 0.5, 0.001);
  EXPECT_NEAR(bottle.bounds.sizes().z(), 0.22, 1e-9);
}

TEST(SceneObjects, TeddyIsAboutTwentyFiveCentimetresTallAndTwentyThick) {
  const SceneObject teddy = make_teddy({0, 0}, 0.0);
  EXPECT_NEAR(teddy.bounds.sizes().z(), 0.278, 0.01);
  EXPECT_GT(teddy.bounds.sizes().x(), 0.2);
  EXPECT_LT(teddy.centre_world.metres.x(), 0.0);  // the legs in front pull the centre forwards
  EXPECT_NE(teddy.centre_world.metres.y(), 0.0);  // one arm raised: not mirror-symmetric
}

// A camera 1 m above the floor looking straight down at a 10 cm box.
struct TopView {
  CameraIntrinsics k = d455_color_640x480();
  T_world_camera world_from_camera{Eigen::Matrix3d(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())),
                                   Eigen::Vector3d(0, 0, 1)};
  Scene scene;
  TopView() { scene.objects.push_back(make_box({0, 0}, 0.0, {0.1, 0.1, 0.1}, 0.0)); }
};

TEST(Renderer, DepthAndInstanceMaskWhereTheGeometrySaysSo) {
  TopView v;
  const RenderedFrame f = render(v.scene, v.k, v.world_from_camera);
  const cv::Point2i centre(static_cast<int>(std::round(v.k.cx_px)), static_cast<int>(std::round(v.k.cy_px)));
  EXPECT_NEAR(f.depth_m.at<float>(centre), 0.9, 1e-4);  // the box top, 0.1 m above the floor
  EXPECT_EQ(f.instance_ids.at<std::uint16_t>(centre), 1);
  EXPECT_NEAR(f.depth_m.at<float>(5, 5), 1.0, 1e-4);  // the floor: z = 1 m for every ray
  // The box top spans 0.1 m at 0.9 m: fx * 0.1 / 0.9 = 42.8 px across.
  const cv::Mat mask = f.instance_mask(0);
  EXPECT_NEAR(cv::boundingRect(mask).width, 384.879 * 0.1 / 0.9, 2.0);
}

TEST(SensorModel, NoiseFollowsTheStereoFormulaAndIsSeeded) {
  const CameraIntrinsics k = d455_color_640x480();
  DepthSensorModel model;
  EXPECT_NEAR(depth_sigma_m(model, 1.0, k.fx_px), 0.08 / (384.879 * 0.095), 1e-12);  // 2.19 mm at 1 m
  const cv::Mat flat(480, 640, CV_32FC1, cv::Scalar(2.0));                           // a wall at 2 m: sigma 8.75 mm
  const cv::Mat colour(480, 640, CV_8UC3, cv::Scalar(100, 100, 100));
  const SensedFrame a = sense(colour, flat, k, model, 3);
  cv::Scalar mean, std;
  cv::meanStdDev(a.depth, mean, std, a.depth > 0);
  EXPECT_NEAR(mean[0], 2000.0, 0.5);
  EXPECT_NEAR(std[0], depth_sigma_m(model, 2.0, k.fx_px) * 1000.0, 0.5);
  EXPECT_EQ(cv::countNonZero(sense(colour, flat, k, model, 3).depth != a.depth), 0);
  EXPECT_GT(cv::countNonZero(sense(colour, flat, k, model, 4).depth != a.depth), 1000);
}

TEST(SensorModel, RangeLimitsQuantisationAndEdges) {
  const CameraIntrinsics k = d455_color_640x480();
  DepthSensorModel perfect;
  perfect.noise_scale = 0.0;
  cv::Mat depth(480, 640, CV_32FC1, cv::Scalar(1.2346f));
  depth(cv::Rect(0, 0, 640, 10)).setTo(0.3f);    // closer than the minimum range
  depth(cv::Rect(0, 470, 640, 10)).setTo(7.0f);  // beyond the maximum
  const cv::Mat colour(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
  const SensedFrame s = sense(colour, depth, k, perfect, 1);
  EXPECT_EQ(s.depth.at<std::uint16_t>(240, 320), 1235);  // to the millimetre
  EXPECT_EQ(s.depth.at<std::uint16_t>(5, 320), 0);
  EXPECT_EQ(s.depth.at<std::uint16_t>(475, 320), 0);
  const SensedFrame noisy = sense(colour, depth, k, DepthSensorModel{}, 1);
  int missing_at_edge = 0;
  for (int u = 0; u < 640; ++u) missing_at_edge += noisy.depth.at<std::uint16_t>(10, u) == 0;
  EXPECT_GT(missing_at_edge, 640 * 0.3);  // about half the edge pixels have no reading
  EXPECT_LT(missing_at_edge, 640 * 0.7);
}

TEST(MaskModel, DegradesLikeAnImperfectSegmenterAndIsSeeded) {
  cv::Mat mask = cv::Mat::zeros(480, 640, CV_8UC1);
  cv::rectangle(mask, cv::Rect(300, 150, 40, 150), cv::Scalar(255), cv::FILLED);
  double iou_sum = 0;
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    const cv::Mat d = degrade_mask(mask, MaskDegradation{}, seed);
    const double iou = mask_iou(d, mask);
    EXPECT_GT(iou, 0.5) << seed;
    EXPECT_LT(iou, 1.0) << seed;
    iou_sum += iou;
    EXPECT_EQ(cv::countNonZero(degrade_mask(mask, MaskDegradation{}, seed) != d), 0);
  }
  EXPECT_GT(iou_sum / 20, 0.75);
  MaskDegradation none{0, 0.0, 6.0, 0.0, 0.25, 0.0, 0.2};
  EXPECT_EQ(cv::countNonZero(degrade_mask(mask, none, 1) != mask), 0);
  EXPECT_EQ(cv::countNonZero(degrade_mask(cv::Mat::zeros(480, 640, CV_8UC1), MaskDegradation{}, 1)), 0);
}

}  // namespace
}  // namespace swoop

namespace swoop {
namespace {

TEST(SceneObjects, MeshFileStandsOnTheSurfaceWithItsVolumeCentroid) {
  const auto dir = test::temp_dir("mesh");
  const std::string path = (dir / "cube.ply").string();
  std::ofstream ply(path);
  ply << "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 12\nproperty list uchar int vertex_indices\nend_header\n";
  for (int i = 0; i < 8; ++i)
    ply << (i & 1) * 0.1 << " " << ((i >> 1) & 1) * 0.1 << " " << ((i >> 2) & 1) * 0.1 << "\n";
  for (const char* f :
       {"0 2 1", "1 2 3", "4 5 6", "5 7 6", "0 1 4", "1 5 4", "2 6 3", "3 6 7", "0 4 2", "2 4 6", "1 3 5", "3 7 5"}) {
    ply << "3 " << f << "\n";
  }
  ply.close();
  const SceneObject cube = make_mesh_object(path, "box", {1.0, 2.0}, 0.3, 2.0);  // 20 cm on a 30 cm stand
  EXPECT_TRUE(cube.centre_world.metres.isApprox(Eigen::Vector3d(1.0, 2.0, 0.4), 1e-6));
  EXPECT_NEAR(cube.bounds.min().z(), 0.3, 1e-6);
  EXPECT_TRUE(cube.intersect({{1.0, 0.0, 0.4}, {0.0, 1.0, 0.0}}).has_value());
  std::ofstream(dir / "not_a_mesh.ply") << "hello";
  EXPECT_EQ(test::error_code_of([&] {
              make_mesh_object((dir / "not_a_mesh.ply").string(), "box", {0, 0}, 0);
            }),
            ErrorCode::unsupported_format);
}

}  // namespace
}  // namespace swoop
