#pragma once
// JPEG through libjpeg-turbo's own API rather than OpenCV's imgcodecs. OpenCV's
// imdecode decodes a cut-off or damaged JPEG with grey filler and says nothing:
// here every warning libjpeg raises (premature end of data, corrupt entropy
// data, a missing end marker) refuses the image. Encoding uses OpenCV's
// settings (baseline, libjpeg's quality tables, 4:2:0), so its bytes are
// OpenCV's, without the 140 shared libraries imgcodecs loads.

#include <cstdint>
#include <opencv2/core.hpp>
#include <span>
#include <vector>

namespace swoop {

// CV_8UC3 BGR. Throws swoop::Error: truncated_payload when the data ends early (no end-of-image marker),
// corrupt_payload for any other warning or error. Check the declared size (image_header.h) first: this
// allocates what the header asks for.
cv::Mat decode_jpeg_bgr(std::span<const std::uint8_t> payload);

// A non-empty CV_8UC3 BGR image at quality 1..100. Throws swoop::Error(invalid_argument).
std::vector<std::uint8_t> encode_jpeg_bgr(const cv::Mat& bgr, int quality);

}  // namespace swoop
