#pragma once
// The native frame message: a Protobuf header (protocol version, sequence
// number, capture and send times, intrinsics and depth scale, codecs and
// payload sizes), then the colour payload, then the depth payload. The receiver
// checks the header against the payloads before it decodes anything.

#include <cstdint>
#include <opencv2/core.hpp>
#include <span>
#include <string>
#include <vector>

#include "codec/depth_codec.h"
#include "geometry/camera_intrinsics.h"

namespace swoop {

constexpr std::uint32_t kFrameProtocolVersion = 1;

struct FrameTimes {
  std::int64_t capture_ns = 0;  // system clock, nanoseconds since the epoch
  std::int64_t send_ns = 0;     // to encode_frame, 0: the moment the encoding ends (the message goes out at once)
};

struct FrameMessage {
  std::string header;  // serialised swoop.wire.FrameHeader
  std::vector<std::uint8_t> color;
  std::vector<std::uint8_t> depth;
};

struct FrameOptions {
  DepthCodec depth_codec = DepthCodec::rvl_zstd;
  int jpeg_quality = 95;
};

// color_bgr: CV_8UC3 and depth: CV_16UC1, both at the intrinsics' size.
FrameMessage encode_frame(const cv::Mat& color_bgr, const cv::Mat& depth, const CameraIntrinsics& intrinsics,
                          std::uint64_t sequence, const FrameTimes& times, const FrameOptions& options = {});

struct DecodedFrame {
  std::uint64_t sequence = 0;
  FrameTimes times;
  CameraIntrinsics intrinsics;
  DepthCodec depth_codec = DepthCodec::rvl_zstd;
  cv::Mat color_bgr;
  cv::Mat depth;
};

// Throws swoop::Error: corrupt_payload (not a header, another protocol version, unknown codec, payload sizes
// or image sizes that disagree with the header, invalid intrinsics), oversized_payload, truncated_payload.
DecodedFrame decode_frame(std::span<const std::uint8_t> header, std::span<const std::uint8_t> color,
                          std::span<const std::uint8_t> depth, const DecodeLimits& limits = {});

// The header with new times, the rest (and so the payloads it describes) untouched: a replayed frame is
// stamped as captured now so that the receiver's staleness check still means something.
// Throws swoop::Error(corrupt_payload) for a header that does not parse.
std::string restamp_frame_header(const std::string& header, const FrameTimes& times);
FrameTimes frame_times_of(const std::string& header);

}  // namespace swoop
