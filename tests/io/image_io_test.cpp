#include "io/image_io.h"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "core/error.h"
#include "support/test_data.h"

namespace swoop {
namespace {

void write_bytes(const std::string& path, const std::vector<uchar>& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

TEST(ImageIo, DepthRoundTripsBitExact) {
  const auto dir = test::temp_dir("image_io");
  cv::Mat depth(48, 64, CV_16UC1);
  cv::randu(depth, 0, 65535);
  write_image((dir / "d.png").string(), depth);
  const cv::Mat back = read_depth_image((dir / "d.png").string());
  ASSERT_EQ(back.type(), CV_16UC1);
  EXPECT_EQ(cv::countNonZero(back != depth), 0);
}

TEST(ImageIo, MaskAcceptsColourAndGreyAndBinarises) {
  const auto dir = test::temp_dir("mask_io");
  cv::Mat colour(10, 10, CV_8UC3, cv::Scalar(0, 0, 0));
  colour(cv::Rect(2, 2, 3, 3)).setTo(cv::Scalar(255, 255, 255));
  write_image((dir / "m.png").string(), colour);
  const cv::Mat mask = read_mask_image((dir / "m.png").string());
  EXPECT_EQ(mask.type(), CV_8UC1);
  EXPECT_EQ(cv::countNonZero(mask), 9);
  EXPECT_EQ(mask.at<uchar>(3, 3), 255);
}

TEST(ImageIo, CorruptTruncatedMissingAndWrongTypeAreNamedErrors) {
  const auto dir = test::temp_dir("bad_images");
  EXPECT_EQ(test::error_code_of([&] { read_color_image((dir / "absent.png").string()); }), ErrorCode::file_not_found);
  write_bytes((dir / "garbage.png").string(), {'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'a', 'g', 'e'});
  EXPECT_EQ(test::error_code_of([&] { read_depth_image((dir / "garbage.png").string()); }), ErrorCode::unreadable_file);
  std::vector<uchar> png;
  cv::imencode(".png", cv::Mat(480, 640, CV_16UC1, cv::Scalar(1234)), png);
  png.resize(png.size() / 3);
  write_bytes((dir / "truncated.png").string(), png);
  EXPECT_EQ(test::error_code_of([&] { read_depth_image((dir / "truncated.png").string()); }),
            ErrorCode::unreadable_file);
  std::vector<uchar> jpeg;
  cv::imencode(".jpg", cv::Mat(64, 64, CV_8UC3, cv::Scalar(1, 2, 3)), jpeg);
  jpeg.resize(jpeg.size() / 2);
  write_bytes((dir / "truncated.jpg").string(), jpeg);
  // libjpeg pads a truncated scan with grey rather than failing; what must hold is no crash.
  EXPECT_NO_FATAL_FAILURE({
    try {
      read_color_image((dir / "truncated.jpg").string());
    } catch (const Error&) {
    }
  });
  write_image((dir / "eight_bit.png").string(), cv::Mat(4, 4, CV_8UC1, cv::Scalar(9)));
  EXPECT_EQ(test::error_code_of([&] { read_depth_image((dir / "eight_bit.png").string()); }),
            ErrorCode::unsupported_format);
  EXPECT_EQ(test::error_code_of([&] { read_color_image(dir.string()); }), ErrorCode::unreadable_file);
  EXPECT_EQ(test::error_code_of([&] { write_image((dir / "no_folder" / "x.png").string(), cv::Mat(2, 2, CV_8UC1)); }),
            ErrorCode::unreadable_file);
}

}  // namespace
}  // namespace swoop
