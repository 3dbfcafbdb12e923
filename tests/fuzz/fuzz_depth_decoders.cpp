// libFuzzer target: every depth decoder on arbitrary bytes. Any input must give
// an image or a swoop::Error; anything else (a crash, a sanitizer report, another
// exception) is a bug.

#include <cstdint>
#include <span>

#include "codec/compressed_depth.h"
#include "codec/depth_codec.h"
#include "core/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> payload(data, size);
  const swoop::DecodeLimits limits{1024, 1024};
  for (swoop::DepthCodec codec : {swoop::DepthCodec::png, swoop::DepthCodec::rvl, swoop::DepthCodec::rvl_zstd}) {
    try {
      const cv::Mat depth = swoop::decode_depth(payload, codec, limits);
      if (depth.type() != CV_16UC1 || depth.cols > limits.max_width_px || depth.rows > limits.max_height_px) {
        __builtin_trap();
      }
    } catch (const swoop::Error&) {
    }
  }
  // image_transport's compressedDepth, every encoding and compression it names.
  for (const char* format : {"16UC1; compressedDepth png", "16UC1; compressedDepth rvl", "32FC1; compressedDepth png",
                             "32FC1; compressedDepth rvl"}) {
    try {
      const cv::Mat depth = swoop::decode_compressed_depth(format, payload, limits);
      if ((depth.type() != CV_16UC1 && depth.type() != CV_32FC1) || depth.cols > limits.max_width_px ||
          depth.rows > limits.max_height_px) {
        __builtin_trap();
      }
    } catch (const swoop::Error&) {
    }
  }
  return 0;
}
