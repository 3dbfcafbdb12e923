#include "wire/imagezmq_message.h"

#include <gtest/gtest.h>

#include "support/test_data.h"

namespace swoop {
namespace {

TEST(ImagezmqMessage, HeadersAreWrittenAsPyzmqWritesThem) {
  EXPECT_EQ(imagezmq_jpg_header("drone"), R"({"msg": "drone"})");
  EXPECT_EQ(imagezmq_image_header("drone", "uint8", {480, 640, 3}),
            R"({"msg": "drone", "dtype": "uint8", "shape": [480, 640, 3]})");
  EXPECT_EQ(imagezmq_jpg_header("a: b, c"), R"({"msg": "a: b, c"})");  // no spaces added inside strings
}

TEST(ImagezmqMessage, ParsesAnySpacingAndNonStringMsg) {
  EXPECT_EQ(parse_imagezmq_header(R"({"msg":"drone_depth"})").msg, "drone_depth");
  EXPECT_EQ(parse_imagezmq_header(R"({"msg": "drone_depth"})").msg, "drone_depth");
  EXPECT_EQ(parse_imagezmq_header(R"({"msg": 1702.25})").msg, "1702.25");
  const ImagezmqHeader image = parse_imagezmq_header(R"({"msg":"x","dtype":"uint16","shape":[480,640]})");
  ASSERT_TRUE(image.is_raw_image());
  EXPECT_EQ(image.shape, (std::vector<int>{480, 640}));
  EXPECT_EQ(imagezmq_image_bytes(image), 480u * 640u * 2u);
  EXPECT_FALSE(parse_imagezmq_header(imagezmq_jpg_header("x")).is_raw_image());
}

TEST(ImagezmqMessage, BadHeadersAreNamedErrors) {
  for (const char* bad : {"", "{", "[1, 2]", R"({"message": "x"})", R"({"msg": "x", "dtype": 3, "shape": [1]})",
                          R"({"msg": "x", "dtype": "uint8"})", R"({"msg": "x", "dtype": "uint8", "shape": [-1]})",
                          R"({"msg": "x", "dtype": "uint8", "shape": [1e9]})",
                          R"({"msg": "x", "dtype": "uint8", "shape": [1, 1, 1, 1, 1]})"}) {
    EXPECT_EQ(test::error_code_of([&] { parse_imagezmq_header(bad); }), ErrorCode::corrupt_payload) << bad;
  }
  EXPECT_EQ(test::error_code_of([] { parse_imagezmq_header(std::string(5000, ' ')); }), ErrorCode::oversized_payload);
  // Found by the fuzzer: a number beyond double throws out_of_range inside the JSON parser, not parse_error.
  EXPECT_EQ(test::error_code_of([] { parse_imagezmq_header(std::string(400, '2')); }), ErrorCode::corrupt_payload);
  EXPECT_EQ(test::error_code_of([] { parse_imagezmq_header(R"({"msg": 1e999})"); }), ErrorCode::corrupt_payload);
  EXPECT_EQ(test::error_code_of(
                [] { imagezmq_image_bytes(parse_imagezmq_header(R"({"msg":"x","dtype":"complex","shape":[2]})")); }),
            ErrorCode::corrupt_payload);
}

}  // namespace
}  // namespace swoop
