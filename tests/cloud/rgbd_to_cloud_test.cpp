#include "cloud/rgbd_to_cloud.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "support/test_data.h"

namespace swoop {
namespace {

CameraIntrinsics tiny_camera() {
  CameraIntrinsics k;
  k.width_px = 4;
  k.height_px = 3;
  k.fx_px = 2.0;
  k.fy_px = 2.0;
  k.cx_px = 1.5;
  k.cy_px = 1.0;
  k.depth_scale_m_per_unit = 0.001;
  return k;
}

TEST(MaskedCloudBuilder, KeepsOnlyMaskedPixelsWithValidDepth) {
  cv::Mat depth = (cv::Mat_<std::uint16_t>(3, 4) << 1000, 0, 2000, 9000,  //
                   500, 1500, 1500, 1500,                                 //
                   1000, 1000, 1000, 1000);
  cv::Mat mask = (cv::Mat_<std::uint8_t>(3, 4) << 255, 255, 255, 255,  //
                  0, 1, 0, 0,                                          //
                  0, 0, 0, 0);
  cv::Mat color(3, 4, CV_8UC3, cv::Scalar(10, 20, 30));  // BGR
  const MaskedCloudBuilder builder(tiny_camera(), DepthRange{0.6, 3.0});
  const PointCloud cloud = builder.build(depth, mask, color);
  // Row 0: (0,0) 1 m kept; (1,0) zero depth; (2,0) 2 m kept; (3,0) 9 m beyond 3 m. Row 1: (1,1) 1.5 m kept.
  ASSERT_EQ(cloud.size(), 3u);
  EXPECT_EQ(cloud.pixel_index, (std::vector<std::int32_t>{0, 2, 5}));
  // Pixel (2, 0) at 2 m: x = (2 - 1.5) / 2 * 2, y = (0 - 1) / 2 * 2.
  EXPECT_DOUBLE_EQ(cloud.points_m[1].x(), 0.5);
  EXPECT_DOUBLE_EQ(cloud.points_m[1].y(), -1.0);
  EXPECT_DOUBLE_EQ(cloud.points_m[1].z(), 2.0);
  EXPECT_FLOAT_EQ(cloud.colors_rgb[0].x(), 30 / 255.0f);  // red comes from the third BGR channel
  EXPECT_FLOAT_EQ(cloud.colors_rgb[0].z(), 10 / 255.0f);
}

TEST(MaskedCloudBuilder, FloatDepthRejectsNaNAndOutOfRange) {
  const float nan = std::nanf("");
  cv::Mat depth = (cv::Mat_<float>(3, 4) << nan, 1.0f, 0.1f, 2.5f,  //
                   -1.0f, nan, 4.0f, 1.25f,                         //
                   0.0f, 0.0f, 0.0f, 0.0f);
  cv::Mat mask(3, 4, CV_8UC1, cv::Scalar(255));
  const MaskedCloudBuilder builder(tiny_camera(), DepthRange{0.2, 3.0});
  const PointCloud cloud = builder.build(depth, mask);
  EXPECT_EQ(cloud.pixel_index, (std::vector<std::int32_t>{1, 3, 7}));
  EXPECT_FALSE(cloud.has_colors());
  for (const auto& p : cloud.points_m) EXPECT_TRUE(p.allFinite());
}

TEST(MaskedCloudBuilder, NamedErrorsForBadFrames) {
  const MaskedCloudBuilder builder(tiny_camera());
  const cv::Mat depth(3, 4, CV_16UC1, cv::Scalar(1000));
  const cv::Mat mask(3, 4, CV_8UC1, cv::Scalar(255));
  EXPECT_EQ(test::error_code_of([&] { builder.build(cv::Mat(3, 5, CV_16UC1, cv::Scalar(1)), mask); }),
            ErrorCode::size_mismatch);
  EXPECT_EQ(test::error_code_of([&] { builder.build(depth, cv::Mat(2, 4, CV_8UC1, cv::Scalar(1))); }),
            ErrorCode::size_mismatch);
  EXPECT_EQ(test::error_code_of([&] { builder.build(depth, mask, cv::Mat(3, 3, CV_8UC3)); }), ErrorCode::size_mismatch);
  EXPECT_EQ(test::error_code_of([&] { builder.build(depth, cv::Mat::zeros(3, 4, CV_8UC1)); }), ErrorCode::empty_mask);
  EXPECT_EQ(test::error_code_of([&] { builder.build(cv::Mat::zeros(3, 4, CV_16UC1), mask); }),
            ErrorCode::no_valid_depth);
  EXPECT_EQ(test::error_code_of([&] { builder.build(cv::Mat(3, 4, CV_8UC1, cv::Scalar(1)), mask); }),
            ErrorCode::invalid_argument);
  EXPECT_EQ(test::error_code_of([&] { builder.build(depth, cv::Mat(3, 4, CV_16UC1, cv::Scalar(1))); }),
            ErrorCode::invalid_argument);
}

TEST(MaskedCloudBuilder, DistortedCameraUsesUndistortedRays) {
  CameraIntrinsics k = d455_color_640x480();
  const MaskedCloudBuilder builder(k);
  cv::Mat depth(480, 640, CV_16UC1, cv::Scalar(1500));
  cv::Mat mask = cv::Mat::zeros(480, 640, CV_8UC1);
  mask.at<std::uint8_t>(20, 30) = 255;
  const PointCloud cloud = builder.build(depth, mask);
  ASSERT_EQ(cloud.size(), 1u);
  const Eigen::Vector3d expected = deproject(k, {30, 20}, 1.5);
  EXPECT_NEAR((cloud.points_m[0] - expected).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace swoop
