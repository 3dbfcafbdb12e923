#pragma once
// Lossy colour: JPEG through libjpeg-turbo's own API (jpeg_codec.h), at quality
// 95 by default as in the paper, with OpenCV's settings; a damaged JPEG is
// refused. The decoder checks the declared size first.

#include <cstdint>
#include <opencv2/core.hpp>
#include <span>
#include <vector>

#include "codec/decode_limits.h"

namespace swoop {

// bgr: CV_8UC3. Throws swoop::Error(invalid_argument) for other images or a quality outside 1..100.
std::vector<std::uint8_t> encode_color_jpeg(const cv::Mat& bgr, int quality = 95);
// JPEG (or PNG) to CV_8UC3 BGR. Throws swoop::Error: oversized_payload for a declared size over the limits,
// truncated_payload / corrupt_payload for a JPEG libjpeg warns about (jpeg_codec.h) or a PNG that does not
// decode.
cv::Mat decode_color(std::span<const std::uint8_t> payload, const DecodeLimits& limits = {});

}  // namespace swoop
