#include "wire/frame_message.h"

#include <gtest/gtest.h>

#include "core/clock.h"
#include "frame_header.pb.h"
#include "sim/synthetic_scene.h"
#include "support/test_data.h"

namespace swoop {
namespace {

using test::bytes_of;

const SyntheticFrame& scene() {
  static const SyntheticFrame frame = render_bottle_scene();
  return frame;
}

DecodedFrame round_trip(const FrameMessage& m) { return decode_frame(bytes_of(m.header), m.color, m.depth); }

TEST(FrameMessage, RoundTripKeepsEverythingTheHeaderCarries) {
  for (DepthCodec codec : {DepthCodec::png, DepthCodec::rvl, DepthCodec::rvl_zstd}) {
    const FrameMessage m =
        encode_frame(scene().color_bgr, scene().depth, scene().intrinsics, 41, {1'000'000'000, 1'003'000'000}, {codec});
    const DecodedFrame f = round_trip(m);
    EXPECT_EQ(f.sequence, 41u);
    EXPECT_EQ(f.times.capture_ns, 1'000'000'000);
    EXPECT_EQ(f.times.send_ns, 1'003'000'000);
    EXPECT_EQ(f.depth_codec, codec);
    EXPECT_EQ(f.intrinsics.distortion, Distortion::inverse_brown_conrady);
    EXPECT_EQ(f.intrinsics.coeffs, scene().intrinsics.coeffs);
    EXPECT_DOUBLE_EQ(f.intrinsics.fx_px, scene().intrinsics.fx_px);
    EXPECT_EQ(cv::countNonZero(f.depth != scene().depth), 0) << kDepthCodecNames.name(codec);  // lossless
    EXPECT_GT(cv::PSNR(f.color_bgr, scene().color_bgr), 35.0);
  }
}

// The camera's header is built once: without a send time given, the frame is stamped as its encoding ends, after
// the codecs (whose time is the "encode" stage), before it goes to the socket.
TEST(FrameMessage, WithoutASendTimeTheFrameIsStampedAsItsEncodingEnds) {
  const std::int64_t before = now_ns();
  const FrameMessage m = encode_frame(scene().color_bgr, scene().depth, scene().intrinsics, 1, {before, 0});
  const std::int64_t after = now_ns();
  const FrameTimes times = frame_times_of(m.header);
  EXPECT_EQ(times.capture_ns, before);
  EXPECT_GE(times.send_ns, before);
  EXPECT_LE(times.send_ns, after);
}

TEST(FrameMessage, HeaderMustAgreeWithThePayloads) {
  const FrameMessage m = encode_frame(scene().color_bgr, scene().depth, scene().intrinsics, 1, {});
  std::string message;
  EXPECT_EQ(test::error_code_of([&] { decode_frame(bytes_of(m.header), m.depth, m.color); }, &message),
            ErrorCode::corrupt_payload);  // payloads swapped
  EXPECT_NE(message.find("disagree"), std::string::npos);
  const std::vector<std::uint8_t> short_color(m.color.begin(), m.color.end() - 1);
  EXPECT_EQ(test::error_code_of([&] { decode_frame(bytes_of(m.header), short_color, m.depth); }),
            ErrorCode::corrupt_payload);
  CameraIntrinsics half = scene().intrinsics;
  half.width_px = 320;
  half.height_px = 240;
  const FrameMessage wrong = encode_frame(scene().color_bgr, scene().depth, half, 1, {});
  // Refused before decoding: the payloads may not declare more than the header's camera.
  EXPECT_EQ(test::error_code_of([&] { round_trip(wrong); }, &message), ErrorCode::oversized_payload);
  EXPECT_NE(message.find("colour payload declares 640x480 pixels, beyond the limit of 320x240"), std::string::npos)
      << message;
}

TEST(FrameMessage, ForeignOrDamagedHeadersAreNamedErrors) {
  const FrameMessage m = encode_frame(scene().color_bgr, scene().depth, scene().intrinsics, 1, {});
  wire::FrameHeader header;
  ASSERT_TRUE(header.ParseFromString(m.header));
  header.set_protocol_version(2);
  std::string message;
  EXPECT_EQ(
      test::error_code_of([&] { decode_frame(bytes_of(header.SerializeAsString()), m.color, m.depth); }, &message),
      ErrorCode::corrupt_payload);
  EXPECT_NE(message.find("protocol version 2"), std::string::npos);
  header.set_protocol_version(kFrameProtocolVersion);
  header.set_depth_codec(static_cast<wire::DepthCodec>(9));
  EXPECT_EQ(test::error_code_of([&] { decode_frame(bytes_of(header.SerializeAsString()), m.color, m.depth); }),
            ErrorCode::corrupt_payload);
  header.set_depth_codec(wire::DEPTH_RVL_ZSTD);
  header.mutable_intrinsics()->set_width_px(100000);
  EXPECT_EQ(test::error_code_of([&] { decode_frame(bytes_of(header.SerializeAsString()), m.color, m.depth); }),
            ErrorCode::oversized_payload);
  EXPECT_EQ(test::error_code_of([&] { decode_frame(bytes_of(m.header.substr(0, 5)), m.color, m.depth); }),
            ErrorCode::corrupt_payload);
  EXPECT_EQ(test::error_code_of([&] { decode_frame(bytes_of(std::string(5000, 'x')), m.color, m.depth); }),
            ErrorCode::oversized_payload);
}

}  // namespace
}  // namespace swoop
