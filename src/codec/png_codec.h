#pragma once
// PNG through libpng's own API (OpenCV's imgcodecs drags some 140 shared
// libraries, GDAL among them, into every process that decodes one image).
// Decoding gives what OpenCV's imdecode gives for the same flags; encoding
// takes the images swoop writes: 8-bit grey, BGR, BGRA, and 16-bit grey depth.

#include <cstdint>
#include <opencv2/core.hpp>
#include <span>
#include <vector>

namespace swoop {

enum class PngPixels {
  bgr8,            // CV_8UC3 whatever the file holds (OpenCV's IMREAD_COLOR)
  grey_any_depth,  // CV_8UC1 or CV_16UC1, colour turned grey (IMREAD_GRAYSCALE | IMREAD_ANYDEPTH)
};

// Throws swoop::Error: truncated_payload when the data ends early, corrupt_payload for anything else libpng
// refuses (a bad signature, a CRC error, an unknown critical chunk). Check the declared size first
// (image_header.h): this allocates what the header asks for.
cv::Mat decode_png(std::span<const std::uint8_t> payload, PngPixels pixels);

// CV_8UC1, CV_8UC3 (BGR), CV_8UC4 (BGRA) or CV_16UC1; compression_level 0..9. Throws swoop::Error
// (invalid_argument) for another type or level.
std::vector<std::uint8_t> encode_png(const cv::Mat& image, int compression_level);

}  // namespace swoop
