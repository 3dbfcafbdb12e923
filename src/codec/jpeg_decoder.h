#pragma once
// JPEG to BGR through libjpeg-turbo's own API rather than OpenCV's imdecode,
// which decodes a cut-off or damaged JPEG with grey filler and says nothing:
// every warning libjpeg raises (premature end of data, corrupt entropy data, a
// missing end marker) refuses the image.

#include <cstdint>
#include <opencv2/core.hpp>
#include <span>

namespace swoop {

// CV_8UC3 BGR. Throws swoop::Error: truncated_payload when the data ends early (no end-of-image marker),
// corrupt_payload for any other warning or error. Check the declared size (image_header.h) first: this
// allocates what the header asks for.
cv::Mat decode_jpeg_bgr(std::span<const std::uint8_t> payload);

}  // namespace swoop
