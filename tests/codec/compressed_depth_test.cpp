// image_transport's compressedDepth, checked against bytes built by hand from its
// documented layout (compressed_depth_image_transport's codec.cpp and rvl_codec.cpp)
// and, for PNG, against the OpenCV calls it makes (imencode level 9, imdecode unchanged).

#include "codec/compressed_depth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "codec/depth_codec.h"
#include "codec/little_endian.h"
#include "sim/synthetic_scene.h"
#include "support/test_data.h"

namespace swoop {
namespace {

using Bytes = std::vector<std::uint8_t>;

bool identical(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a != b) == 0;
}

Bytes header(float a, float b) {
  Bytes h(12);
  put_u32(h.data(), 0);  // INV_DEPTH
  put_f32(h.data() + 4, a);
  put_f32(h.data() + 8, b);
  return h;
}

Bytes joined(Bytes a, const Bytes& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(CompressedDepth, RvlOf16BitDepthIsTheDocumentedBytes) {
  const cv::Mat depth = (cv::Mat_<std::uint16_t>(2, 2) << 0, 1000, 1000, 0);
  // Runs: 1 zero, 2 values (zigzagged deltas 2000 and 0), 1 zero, 0 values. Nibbles, low bits first with the
  // top bit for "more": 1 | 2 | 8 A F 3 (2000) | 0 | 1 | 0, packed into 32-bit words from the top, stored
  // little-endian, the last padded with zeros.
  const Bytes expected = joined(header(0.0f, 0.0f), {2, 0, 0, 0, 2, 0, 0, 0,  // columns, rows
                                                     0x01, 0xF3, 0x8A, 0x12, 0, 0, 0, 0});
  const CompressedDepthImage image = encode_compressed_depth(depth, {.codec = CompressedDepthCodec::rvl});
  EXPECT_EQ(image.format, "16UC1; compressedDepth rvl");
  EXPECT_EQ(image.data, expected);
  EXPECT_TRUE(identical(decode_compressed_depth("16UC1; compressedDepth rvl", expected), depth));
}

TEST(CompressedDepth, FloatMetresAreQuantisedInverseDepthAsThePublisherComputesIt) {
  const float nan = std::nanf("");
  const cv::Mat metres = (cv::Mat_<float>(1, 4) << 1.0f, 2.0f, nan, 12.0f);
  // z0 = 100, depth_max = 10: A = 100 * 101 = 10100, B = 1 - 10100 / 10 = -1009; q = A / d + B.
  const CompressedDepthImage image = encode_compressed_depth(metres, {.codec = CompressedDepthCodec::rvl});
  EXPECT_EQ(image.format, "32FC1; compressedDepth rvl");
  ASSERT_GT(image.data.size(), 20u);
  EXPECT_EQ(Bytes(image.data.begin(), image.data.begin() + 12), header(10100.0f, -1009.0f));
  const cv::Mat q = decode_rvl_words(std::span(image.data).subspan(20), 4, 1);
  EXPECT_TRUE(identical(q, (cv::Mat_<std::uint16_t>(1, 4) << 9091, 4041, 0, 0)));  // NaN and beyond 10 m: none
  const cv::Mat back = decode_compressed_depth(image.format, image.data);
  ASSERT_EQ(back.type(), CV_32FC1);
  EXPECT_EQ(back.at<float>(0, 0), 1.0f);  // 10100 / (9091 + 1009)
  EXPECT_EQ(back.at<float>(0, 1), 2.0f);
  EXPECT_TRUE(std::isnan(back.at<float>(0, 2)));
  EXPECT_TRUE(std::isnan(back.at<float>(0, 3)));
}

TEST(CompressedDepth, PngBothWaysWithTheCallsImageTransportMakes) {
  cv::Mat depth = render_bottle_scene().depth.clone();
  depth.at<std::uint16_t>(5, 5) = 12000;  // beyond the publisher's 10 m: it writes 0
  // Theirs -> ours: the header, then cv::imencode(".png", level 9).
  Bytes png;
  ASSERT_TRUE(cv::imencode(".png", depth, png, {cv::IMWRITE_PNG_COMPRESSION, 9}));
  EXPECT_TRUE(identical(decode_compressed_depth("16UC1; compressedDepth png", joined(header(0, 0), png)), depth));
  // Ours -> theirs: cv::imdecode(IMREAD_UNCHANGED) of what follows the header.
  const CompressedDepthImage image = encode_compressed_depth(depth);
  EXPECT_EQ(image.format, "16UC1; compressedDepth png");
  const cv::Mat theirs = cv::imdecode(Bytes(image.data.begin() + 12, image.data.end()), cv::IMREAD_UNCHANGED);
  cv::Mat filtered = depth.clone();
  filtered.setTo(0, depth > 10000);
  EXPECT_TRUE(identical(theirs, filtered));
}

TEST(CompressedDepth, RoundTripsEveryEncodingAndCompression) {
  const cv::Mat depth = render_bottle_scene().depth;  // its far wall is beyond 10 m: let it through
  for (const CompressedDepthCodec codec : {CompressedDepthCodec::png, CompressedDepthCodec::rvl}) {
    const CompressedDepthOptions options{.codec = codec, .depth_max_m = 65.535};
    const CompressedDepthImage image = encode_compressed_depth(depth, options);
    EXPECT_TRUE(identical(decode_compressed_depth(image.format, image.data), depth)) << image.format;
    cv::Mat metres;
    depth.convertTo(metres, CV_32FC1, 0.001);
    const CompressedDepthImage inverse = encode_compressed_depth(metres, {.codec = codec, .depth_max_m = 70.0});
    const cv::Mat back = decode_compressed_depth(inverse.format, inverse.data);
    for (int v = 0; v < depth.rows; v += 7) {
      for (int u = 0; u < depth.cols; u += 7) {
        const float d = metres.at<float>(v, u);
        if (d <= 0.0f) continue;
        // One quantisation step at d is about d^2 / A: 0.1 mm at 1 m, 0.9 mm at 3 m, 0.4 m at 64 m.
        EXPECT_NEAR(back.at<float>(v, u), d, d * d / 10100.0f * 1.01f + 1e-6f)
            << inverse.format << " at " << u << "," << v;
      }
    }
  }
}

TEST(CompressedDepth, FormatStringsOfEveryVersion) {
  const cv::Mat depth = (cv::Mat_<std::uint16_t>(1, 2) << 500, 0);
  Bytes png;
  ASSERT_TRUE(cv::imencode(".png", depth, png));
  const Bytes data = joined(header(0, 0), png);
  for (const char* format :
       {"16UC1", "16UC1; compressedDepth", "mono16; compressedDepth png", " 16UC1 ;compressedDepth png"}) {
    EXPECT_TRUE(identical(decode_compressed_depth(format, data), depth)) << format;
  }
  EXPECT_EQ(test::error_code_of([&] { decode_compressed_depth("bgr8; compressedDepth png", data); }),
            ErrorCode::unsupported_format);
  EXPECT_EQ(test::error_code_of([&] { decode_compressed_depth("16UC1; compressedDepth jpeg", data); }),
            ErrorCode::unsupported_format);
  EXPECT_EQ(test::error_code_of([&] { decode_compressed_depth("16UC1; compressed png", data); }),
            ErrorCode::unsupported_format);
}

TEST(CompressedDepth, BadDataAreNamedErrors) {
  const auto error_of = [](const char* format, const Bytes& data) {
    return test::error_code_of([&] { decode_compressed_depth(format, data, {640, 480}); });
  };
  const char* rvl = "16UC1; compressedDepth rvl";
  EXPECT_EQ(error_of(rvl, header(0, 0)), ErrorCode::truncated_payload);  // nothing after the header
  EXPECT_EQ(error_of(rvl, joined(header(0, 0), {2, 0, 0})), ErrorCode::truncated_payload);
  EXPECT_EQ(error_of(rvl, joined(header(0, 0), {0x88, 0x13, 0, 0, 0x88, 0x13, 0, 0, 1, 0, 0, 0})),  // 5000 x 5000
            ErrorCode::oversized_payload);
  EXPECT_EQ(error_of(rvl, joined(header(0, 0), {0xFF, 0xFF, 0xFF, 0xFF, 1, 0, 0, 0, 1, 0, 0, 0})),
            ErrorCode::oversized_payload);
  EXPECT_EQ(error_of(rvl, joined(header(0, 0), {2, 0, 0, 0, 2, 0, 0, 0, 0x01, 0xF3})),  // words cut short
            ErrorCode::truncated_payload);
  Bytes grey8;
  ASSERT_TRUE(cv::imencode(".png", cv::Mat(4, 4, CV_8UC1, cv::Scalar(9)), grey8));
  EXPECT_EQ(error_of("16UC1; compressedDepth png", joined(header(0, 0), grey8)), ErrorCode::corrupt_payload);
  EXPECT_EQ(error_of("16UC1; compressedDepth png", joined(header(0, 0), Bytes(32, 'x'))),
            ErrorCode::corrupt_payload);  // not a PNG
  const Bytes words = {2, 0, 0, 0, 2, 0, 0, 0, 0x01, 0xF3, 0x8A, 0x12, 0, 0, 0, 0};
  EXPECT_EQ(error_of("32FC1; compressedDepth rvl", joined(header(std::nanf(""), 0), words)),
            ErrorCode::corrupt_payload);
  EXPECT_EQ(test::error_code_of([] { encode_compressed_depth(cv::Mat(2, 2, CV_8UC1)); }), ErrorCode::invalid_argument);
  EXPECT_EQ(test::error_code_of([] { encode_compressed_depth(cv::Mat()); }), ErrorCode::invalid_argument);
}

}  // namespace
}  // namespace swoop
