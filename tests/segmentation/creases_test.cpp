// Creases on hand-made depth: a concave line between two surfaces is cut, a slope and a short dip are not.

#include "segmentation/creases.h"

#include <gtest/gtest.h>

namespace swoop {
namespace {

constexpr int kWidth = 640, kHeight = 480;

cv::Mat cut(const cv::Mat& depth_m) {
  cv::Mat off_support(depth_m.size(), CV_8UC1, cv::Scalar(255));
  cut_creases(depth_m, GeometricSegmenterConfig{}, off_support);
  return off_support;
}

TEST(Creases, TheLineWhereTwoSurfacesMeetBehindTheirNeighboursIsCut) {
  cv::Mat depth(kHeight, kWidth, CV_32FC1);
  for (int u = 0; u < kWidth; ++u) depth.col(u).setTo(1.0 - 0.01 * std::abs(u - 320));  // farthest at u = 320
  const cv::Mat off = cut(depth);
  for (int v : {10, 240, 470}) EXPECT_EQ(off.at<std::uint8_t>(v, 320), 0) << v;
  EXPECT_EQ(off.at<std::uint8_t>(240, 300), 255);
  EXPECT_EQ(off.at<std::uint8_t>(240, 340), 255);
}

TEST(Creases, ASlopeAndADipNoTallerThanWideAreNotCreases) {
  cv::Mat depth(kHeight, kWidth, CV_32FC1);
  for (int u = 0; u < kWidth; ++u) depth.col(u).setTo(1.0 + 0.002 * u);
  EXPECT_EQ(cv::countNonZero(cut(depth)), kWidth * kHeight);
  // A 12 x 12 px pit (a cup's inside seen from above): concave all over, but a blob, not a line.
  for (int v = 200; v < 212; ++v) {
    for (int u = 300; u < 312; ++u) depth.at<float>(v, u) += 0.05f;
  }
  EXPECT_EQ(cut(depth).at<std::uint8_t>(205, 305), 255);
}

}  // namespace
}  // namespace swoop
