#pragma once
// What a PNG or JPEG payload declares about itself, read before any decoder
// allocates for it, so that a forged header cannot ask for gigabytes.

#include <cstdint>
#include <span>

namespace swoop {

enum class ImageFormat { png, jpeg };

struct ImageHeader {
  ImageFormat format = ImageFormat::png;
  int width_px = 0;
  int height_px = 0;
  int channels = 0;
  int bits_per_channel = 0;
};

// Throws swoop::Error: truncated_payload or corrupt_payload (neither PNG nor JPEG, or a broken header).
ImageHeader read_image_header(std::span<const std::uint8_t> payload);

}  // namespace swoop
