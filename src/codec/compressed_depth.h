#pragma once
// ROS image_transport's "compressedDepth" format (compressed_depth_image_transport),
// as a sensor_msgs/CompressedImage carries it, read and written byte-compatibly:
//   format  "<encoding>; compressedDepth <png|rvl>", e.g. "16UC1; compressedDepth rvl"
//           (no "; ..." at all: PNG, as the first versions wrote)
//   data    a 12-byte header, little-endian: i32 0 (INV_DEPTH), f32 quantisation A, f32 B;
//           then a PNG, or u32 columns, u32 rows and the RVL words.
// 16-bit depth (16UC1, mono16) is stored as it is (the header's A and B unused); 32-bit float metres
// (32FC1) as quantised inverse depth: q = A / d + B with A = z0 (z0 + 1), B = 1 - A / depth_max, and
// back d = A / (q - B), 0 meaning no reading (NaN).

#include <cstdint>
#include <opencv2/core.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "codec/decode_limits.h"

namespace swoop {

enum class CompressedDepthCodec { png, rvl };

// The defaults of compressed_depth_image_transport's publisher.
struct CompressedDepthOptions {
  CompressedDepthCodec codec = CompressedDepthCodec::png;
  int png_level = 9;
  double depth_max_m = 10.0;          // 16-bit: values above it in millimetres become 0, as the publisher does
  double depth_quantization = 100.0;  // z0 of the inverse-depth quantisation (32-bit only)
};

struct CompressedDepthImage {
  std::string format;
  std::vector<std::uint8_t> data;
};

// depth: CV_16UC1 (the encoding "16UC1") or CV_32FC1 metres ("32FC1"). Throws swoop::Error(invalid_argument)
// for another image or a PNG level outside 0..9.
CompressedDepthImage encode_compressed_depth(const cv::Mat& depth, const CompressedDepthOptions& options = {});

// CV_16UC1 for 16-bit encodings, CV_32FC1 metres (NaN where there is no reading) for 32FC1. Throws
// swoop::Error: unsupported_format (an encoding or compression it does not name), truncated_payload,
// corrupt_payload, oversized_payload (beyond `limits`), and the PNG and RVL decoders' errors.
cv::Mat decode_compressed_depth(std::string_view format, std::span<const std::uint8_t> data,
                                const DecodeLimits& limits = {});

}  // namespace swoop
