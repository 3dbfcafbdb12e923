#include "codec/depth_codec.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <random>

#include "codec/color_codec.h"
#include "io/real_data.h"
#include "sim/synthetic_scene.h"
#include "support/test_data.h"

namespace swoop {
namespace {

constexpr DepthCodec kCodecs[] = {DepthCodec::png, DepthCodec::rvl, DepthCodec::rvl_zstd};

bool identical(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a != b) == 0;
}

void expect_round_trip(const cv::Mat& depth) {
  for (DepthCodec codec : kCodecs) {
    const auto payload = encode_depth(depth, codec);
    EXPECT_TRUE(identical(decode_depth(payload, codec), depth)) << kDepthCodecNames.name(codec);
  }
}

TEST(Rvl, HandEncodedRuns) {
  // Runs: 2 zeros, 2 values (deltas +5, +1), 1 zero, 1 value (delta +1); zigzagged deltas 10, 2, 2.
  // Nibbles, first in the high bits: 2 | 2 | 10 as 0xA 0x1 (low 3 bits with the "more" bit, then 1) | 2 |
  // 1 | 1 | 2: eight nibbles, one word.
  const cv::Mat depth = (cv::Mat_<std::uint16_t>(2, 3) << 0, 0, 5, 6, 0, 7);
  const auto payload = encode_rvl(depth);
  ASSERT_EQ(payload.size(), 16u + 4u);
  EXPECT_EQ(std::string(payload.begin(), payload.begin() + 4), "RVL1");
  EXPECT_EQ(payload[4], 3);  // width
  EXPECT_EQ(payload[8], 2);  // height
  const std::uint32_t word = payload[16] | payload[17] << 8 | payload[18] << 16 | std::uint32_t{payload[19]} << 24;
  EXPECT_EQ(word, 0x22A12112u);
  EXPECT_TRUE(identical(decode_rvl(payload), depth));
}

TEST(DepthCodecs, RoundTripEdgePatterns) {
  expect_round_trip(cv::Mat::zeros(48, 64, CV_16UC1));
  expect_round_trip(cv::Mat(48, 64, CV_16UC1, cv::Scalar(65535)));
  cv::Mat noise(48, 64, CV_16UC1);
  cv::randu(noise, 0, 65536);
  expect_round_trip(noise);
  cv::Mat sparse = noise.clone();
  sparse.setTo(0, noise < 40000);
  expect_round_trip(sparse);
  expect_round_trip((cv::Mat_<std::uint16_t>(1, 2) << 1, 65535));
  // The longest RVL codes: every delta at the 16-bit extremes, with and without zero runs between.
  cv::Mat extremes(48, 64, CV_16UC1), checkerboard(48, 64, CV_16UC1);
  for (int v = 0; v < 48; ++v) {
    for (int u = 0; u < 64; ++u) {
      extremes.at<std::uint16_t>(v, u) = (u + v) % 2 ? 65535 : 1;
      checkerboard.at<std::uint16_t>(v, u) = (u + v) % 2 ? 0 : (u % 4 ? 65535 : 1);
    }
  }
  expect_round_trip(extremes);
  expect_round_trip(checkerboard);
  expect_round_trip(render_bottle_scene().depth);
}

TEST(DepthCodecs, BitExactOnEveryRealDepthFrame) {
  SWOOP_SKIP_WITHOUT_DATA();
  const auto frames = real_rgbd_frames(test::data_dir());
  ASSERT_GE(frames.size(), 10u);
  for (const RealFrameFiles& files : frames) {
    SCOPED_TRACE(files.name);
    expect_round_trip(load_real_frame(files).depth);
  }
}

// Depth as the demo's synthetic camera streams it: with the sensor's millimetre noise.
cv::Mat noisy_bottle_depth() {
  SyntheticSceneConfig scene;
  scene.depth_noise_m = 0.001;
  return render_bottle_scene(scene).depth;
}

TEST(DepthCodecs, RvlZstdCompressesBetterThanPngLevel2) {
  const cv::Mat depth = noisy_bottle_depth();
  EXPECT_LT(encode_depth(depth, DepthCodec::rvl_zstd).size(), encode_depth(depth, DepthCodec::png).size());
}

TEST(DepthCodecs, RvlZstdBeatsPngLevel2OnEveryRealFrame) {
  SWOOP_SKIP_WITHOUT_DATA();
  for (const RealFrameFiles& files : real_rgbd_frames(test::data_dir())) {
    const cv::Mat depth = load_real_frame(files).depth;
    EXPECT_LT(encode_depth(depth, DepthCodec::rvl_zstd).size(), encode_depth(depth, DepthCodec::png).size())
        << files.name;
  }
}

// The default skips zstd's match search; on sensor depth the search would find
// next to nothing (only noise-free renderings repeat themselves).
TEST(DepthCodecs, MatchSearchBuysLittleOnSensorDepth) {
  const cv::Mat depth = noisy_bottle_depth();
  DepthCodecOptions level_1;
  level_1.zstd_level = 1;
  const auto fastest = encode_depth(depth, DepthCodec::rvl_zstd);
  const auto searched = encode_depth(depth, DepthCodec::rvl_zstd, level_1);
  EXPECT_LT(static_cast<double>(fastest.size()), 1.02 * static_cast<double>(searched.size()));
  EXPECT_TRUE(identical(decode_depth(searched, DepthCodec::rvl_zstd), depth));
}

TEST(DepthCodecs, EveryTruncationIsANamedError) {
  const cv::Mat depth = render_bottle_scene().depth(cv::Rect(280, 180, 80, 60)).clone();
  for (DepthCodec codec : kCodecs) {
    const auto payload = encode_depth(depth, codec);
    for (std::size_t n = 0; n < payload.size(); ++n) {
      const std::span<const std::uint8_t> prefix(payload.data(), n);
      EXPECT_THROW(decode_depth(prefix, codec), Error) << kDepthCodecNames.name(codec) << " prefix " << n;
    }
  }
}

TEST(DepthCodecs, FlippedBytesAreCaughtOrHarmless) {
  const cv::Mat depth = render_bottle_scene().depth(cv::Rect(280, 180, 80, 60)).clone();
  std::mt19937 rng(11);
  for (DepthCodec codec : kCodecs) {
    const auto payload = encode_depth(depth, codec);
    int caught = 0;
    for (int trial = 0; trial < 300; ++trial) {
      auto damaged = payload;
      damaged[rng() % damaged.size()] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
      try {
        EXPECT_TRUE(identical(decode_depth(damaged, codec), depth))
            << kDepthCodecNames.name(codec) << ": silent corruption";
      } catch (const Error&) {
        ++caught;
      }
    }
    EXPECT_GT(caught, 250) << kDepthCodecNames.name(codec);
  }
}

TEST(DepthCodecs, OversizedDeclarationsAreRefusedBeforeDecoding) {
  auto rvl = encode_rvl(cv::Mat::zeros(4, 4, CV_16UC1));
  rvl[4] = 0xFF, rvl[5] = 0xFF, rvl[6] = 0xFF, rvl[7] = 0x7F;  // width 2^31 - 1
  EXPECT_EQ(test::error_code_of([&] { decode_rvl(rvl); }), ErrorCode::oversized_payload);
  auto png = encode_depth(cv::Mat::zeros(4, 4, CV_16UC1), DepthCodec::png);
  png[16] = 0x00, png[17] = 0x01, png[18] = 0x00, png[19] = 0x00;  // width 65536
  EXPECT_EQ(test::error_code_of([&] { decode_depth(png, DepthCodec::png); }), ErrorCode::oversized_payload);
  const DecodeLimits small{32, 32};
  const auto big = encode_depth(cv::Mat::zeros(48, 64, CV_16UC1), DepthCodec::rvl_zstd);
  EXPECT_EQ(test::error_code_of([&] { decode_depth(big, DepthCodec::rvl_zstd, small); }), ErrorCode::oversized_payload);
}

TEST(DepthCodecs, WrongTypesAreNamedErrors) {
  EXPECT_EQ(test::error_code_of([] { encode_depth(cv::Mat::zeros(4, 4, CV_8UC1), DepthCodec::rvl); }),
            ErrorCode::invalid_argument);
  std::vector<std::uint8_t> eight_bit;
  cv::imencode(".png", cv::Mat::zeros(4, 4, CV_8UC1), eight_bit);
  EXPECT_EQ(test::error_code_of([&] { decode_depth(eight_bit, DepthCodec::png); }), ErrorCode::corrupt_payload);
  const auto jpeg = encode_color_jpeg(cv::Mat::zeros(8, 8, CV_8UC3));
  EXPECT_EQ(test::error_code_of([&] { decode_depth(jpeg, DepthCodec::png); }), ErrorCode::corrupt_payload);
  EXPECT_EQ(test::error_code_of([&] { decode_depth(jpeg, DepthCodec::rvl); }), ErrorCode::corrupt_payload);
  EXPECT_EQ(test::error_code_of([&] { decode_depth(jpeg, DepthCodec::rvl_zstd); }), ErrorCode::corrupt_payload);
  EXPECT_EQ(kDepthCodecNames.parse("rvl_zstd"), DepthCodec::rvl_zstd);
  EXPECT_THROW(kDepthCodecNames.parse("lz4"), std::invalid_argument);
}

TEST(ColorCodec, JpegQuality95KeepsTheImage) {
  const cv::Mat color = render_bottle_scene().color_bgr;
  const auto payload = encode_color_jpeg(color);
  const cv::Mat back = decode_color(payload);
  ASSERT_EQ(back.size(), color.size());
  EXPECT_GT(cv::PSNR(back, color), 35.0);
  EXPECT_LT(payload.size(), color.total() * 3 / 4);
}

TEST(ColorCodec, BadPayloadsAreNamedErrors) {
  const auto payload = encode_color_jpeg(render_bottle_scene().color_bgr);
  for (std::size_t n : {0u, 1u, 2u, 10u, 100u}) {
    EXPECT_THROW(decode_color(std::span<const std::uint8_t>(payload.data(), n)), Error) << n;
  }
  auto forged = payload;
  for (std::size_t i = 2; i + 9 < forged.size(); ++i) {  // the frame header's height and width
    if (forged[i] == 0xFF && forged[i + 1] == 0xC0) {
      forged[i + 5] = 0xEA, forged[i + 6] = 0x60, forged[i + 7] = 0xEA, forged[i + 8] = 0x60;  // 60000x60000
      break;
    }
  }
  EXPECT_EQ(test::error_code_of([&] { decode_color(forged); }), ErrorCode::oversized_payload);
  const std::vector<std::uint8_t> junk(64, 0x42);
  EXPECT_EQ(test::error_code_of([&] { decode_color(junk); }), ErrorCode::corrupt_payload);
  EXPECT_EQ(test::error_code_of([] { encode_color_jpeg(cv::Mat::zeros(4, 4, CV_16UC1)); }),
            ErrorCode::invalid_argument);
}

// OpenCV's imdecode gives such payloads grey filler and no word: ours refuses them, and decodes whole ones to
// the same pixels.
TEST(ColorCodec, CutOrDamagedJpegIsRefusedNotFilledWithGrey) {
  const auto payload = encode_color_jpeg(render_bottle_scene().color_bgr);
  const cv::Mat whole = decode_color(payload);
  const cv::Mat by_opencv = cv::imdecode(payload, cv::IMREAD_COLOR);
  EXPECT_EQ(cv::norm(whole, by_opencv, cv::NORM_INF), 0.0);
  const auto cut = [&](double fraction) {
    return std::vector<std::uint8_t>(
        payload.begin(), payload.begin() + static_cast<std::ptrdiff_t>(fraction * static_cast<double>(payload.size())));
  };
  for (double fraction : {0.5, 0.9, 0.99}) {
    const auto prefix = cut(fraction);
    EXPECT_FALSE(cv::imdecode(prefix, cv::IMREAD_COLOR).empty()) << "OpenCV accepts the cut at " << fraction;
    EXPECT_EQ(test::error_code_of([&] { decode_color(prefix); }), ErrorCode::truncated_payload) << fraction;
  }
  const std::vector<std::uint8_t> no_end_marker(payload.begin(), payload.end() - 2);
  EXPECT_EQ(test::error_code_of([&] { decode_color(no_end_marker); }), ErrorCode::truncated_payload);
  auto cut_then_marked = cut(0.5);
  cut_then_marked.insert(cut_then_marked.end(), {0xFF, 0xD9});  // a forged end after half the data
  EXPECT_EQ(test::error_code_of([&] { decode_color(cut_then_marked); }), ErrorCode::corrupt_payload);
}

}  // namespace
}  // namespace swoop
