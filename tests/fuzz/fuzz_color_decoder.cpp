// libFuzzer target: the colour decoder on arbitrary bytes (see fuzz_depth_decoders.cpp).

#include <cstdint>
#include <span>

#include "codec/color_codec.h"
#include "core/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const swoop::DecodeLimits limits{1024, 1024};
  try {
    const cv::Mat bgr = swoop::decode_color(std::span<const std::uint8_t>(data, size), limits);
    if (bgr.type() != CV_8UC3 || bgr.cols > limits.max_width_px || bgr.rows > limits.max_height_px) __builtin_trap();
  } catch (const swoop::Error&) {
  }
  return 0;
}
