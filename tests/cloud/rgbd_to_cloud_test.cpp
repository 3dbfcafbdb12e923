#include "cloud/rgbd_to_cloud.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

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

// What build() must give, written the plain way: every pixel in image order.
PointCloud every_pixel(const CameraIntrinsics& k, const DepthRange& range, const cv::Mat& depth, const cv::Mat& mask,
                       const cv::Mat& color) {
  PointCloud cloud;
  const RayTable rays(k);
  for (int v = 0; v < k.height_px; ++v) {
    for (int u = 0; u < k.width_px; ++u) {
      const double z = depth.at<std::uint16_t>(v, u) * k.depth_scale_m_per_unit;
      if (mask.at<std::uint8_t>(v, u) == 0 || depth.at<std::uint16_t>(v, u) == 0 || z < range.min_m || z > range.max_m)
        continue;
      cloud.points_m.push_back(rays.point_m(v * k.width_px + u, z));
      cloud.pixel_index.push_back(v * k.width_px + u);
      const cv::Vec3b bgr = color.at<cv::Vec3b>(v, u);
      cloud.colors_rgb.emplace_back(bgr[2] / 255.0f, bgr[1] / 255.0f, bgr[0] / 255.0f);
    }
  }
  return cloud;
}

// Widths that are and are not multiples of the scan's 8- and 32-pixel blocks,
// sparse and dense masks (object pixels in the last columns, lone pixels, whole
// runs), depth holes, and depths on both sides of the range's ends.
TEST(MaskedCloudBuilder, GivesEveryKeptPixelInImageOrderForAnyWidthAndMask) {
  std::mt19937 rng(7);
  for (const int width : {1, 5, 8, 31, 32, 37, 70, 640}) {
    for (const double object_share : {0.002, 0.3, 1.0}) {
      SCOPED_TRACE(std::to_string(width) + " px wide, object share " + std::to_string(object_share));
      CameraIntrinsics k = tiny_camera();
      k.width_px = width;
      k.height_px = 9;
      k.cx_px = width / 2.0;
      cv::Mat depth(k.height_px, width, CV_16UC1), mask(k.height_px, width, CV_8UC1),
          color(k.height_px, width, CV_8UC3);
      cv::randu(color, 0, 256);
      std::uniform_int_distribution<int> mm(595, 3005);
      std::bernoulli_distribution object(object_share), hole(0.1);
      for (int v = 0; v < k.height_px; ++v) {
        for (int u = 0; u < width; ++u) {
          mask.at<std::uint8_t>(v, u) = object(rng) ? static_cast<std::uint8_t>(1 + rng() % 255) : 0;
          depth.at<std::uint16_t>(v, u) = hole(rng) ? 0 : static_cast<std::uint16_t>(mm(rng));
        }
      }
      mask.at<std::uint8_t>(k.height_px - 1, width - 1) = 255;  // the very last pixel
      depth.at<std::uint16_t>(k.height_px - 1, width - 1) = 1000;
      const DepthRange range{0.6, 3.0};
      const PointCloud ours = MaskedCloudBuilder(k, range).build(depth, mask, color);
      const PointCloud expected = every_pixel(k, range, depth, mask, color);
      EXPECT_EQ(ours.pixel_index, expected.pixel_index);
      EXPECT_EQ(ours.points_m, expected.points_m);
      EXPECT_EQ(ours.colors_rgb, expected.colors_rgb);
    }
  }
}

TEST(MaskedCloudBuilder, ReadsAMaskThatIsAViewIntoALargerImage) {
  const CameraIntrinsics k = tiny_camera();
  cv::Mat big_mask = cv::Mat::zeros(5, 40, CV_8UC1), big_depth(5, 40, CV_16UC1, cv::Scalar(1000));
  big_mask.at<std::uint8_t>(2, 13) = 255;  // (u, v) = (3, 1) of the 4x3 view at (10, 1)
  const cv::Rect view(10, 1, k.width_px, k.height_px);
  const PointCloud cloud = MaskedCloudBuilder(k).build(big_depth(view), big_mask(view));
  EXPECT_EQ(cloud.pixel_index, (std::vector<std::int32_t>{1 * k.width_px + 3}));
}

}  // namespace
}  // namespace swoop
