#include "sim/farther_view.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "support/test_data.h"

namespace swoop {
namespace {

// Twice as far: a 4 px patch 38-41 px right of and 18-21 px below the principal point (320, 240) becomes a 2 px one
// 19-20 and 9-10 px from it (pixel i of the half-size image is the source's 2i and 2i + 1, placed at (160, 120)),
// its depth doubled; the principal point stays; what the shrunk image does not cover is grey without depth.
TEST(FartherView, TwiceAsFarHalvesOffsetsAboutThePrincipalPointAndDoublesDepth) {
  const CameraIntrinsics k{640, 480, 500, 500, 320, 240};
  cv::Mat colour(480, 640, CV_8UC3, cv::Scalar(10, 20, 30)), depth(480, 640, CV_16UC1, cv::Scalar(1000));
  cv::Mat mask = cv::Mat::zeros(480, 640, CV_8UC1);
  colour(cv::Rect(358, 258, 4, 4)).setTo(cv::Scalar(200, 100, 50));
  depth(cv::Rect(358, 258, 4, 4)).setTo(1500);
  mask(cv::Rect(358, 258, 4, 4)).setTo(255);
  const FartherView v = seen_farther(colour, depth, mask, k, 2.0);
  EXPECT_EQ(v.color_bgr.at<cv::Vec3b>(250, 340), cv::Vec3b(200, 100, 50));  // the area average of the patch
  EXPECT_EQ(v.depth.at<std::uint16_t>(250, 340), 3000);
  EXPECT_EQ(cv::boundingRect(v.mask), cv::Rect(339, 249, 2, 2));
  EXPECT_EQ(v.depth.at<std::uint16_t>(240, 320), 2000);
  EXPECT_EQ(v.depth.at<std::uint16_t>(10, 10), 0);
  EXPECT_EQ(v.color_bgr.at<cv::Vec3b>(10, 10), cv::Vec3b(114, 114, 114));
}

TEST(FartherView, FarReadingsPastSixteenBitsAreDroppedAndBadInputIsANamedError) {
  const CameraIntrinsics k{64, 48, 50, 50, 32, 24};
  const cv::Mat colour(48, 64, CV_8UC3, cv::Scalar(0)), depth(48, 64, CV_16UC1, cv::Scalar(40000));
  EXPECT_EQ(seen_farther(colour, depth, {}, k, 2.0).depth.at<std::uint16_t>(24, 32), 0);
  EXPECT_EQ(test::error_code_of([&] { seen_farther(colour, depth, {}, k, 0.5); }), ErrorCode::invalid_argument);
  EXPECT_EQ(test::error_code_of([&] { seen_farther(colour, cv::Mat(48, 64, CV_32FC1), {}, k, 2.0); }),
            ErrorCode::invalid_argument);
  EXPECT_EQ(test::error_code_of([&] { seen_farther(colour, depth, cv::Mat(10, 10, CV_8UC1), k, 2.0); }),
            ErrorCode::invalid_argument);
}

}  // namespace
}  // namespace swoop
