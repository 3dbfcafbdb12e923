#include "codec/image_header.h"

#include <cstring>

#include "core/error.h"

namespace swoop {

namespace {

std::uint32_t be32(const std::uint8_t* p) {
  return std::uint32_t{p[0]} << 24 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[2]} << 8 | p[3];
}
int be16(const std::uint8_t* p) { return p[0] << 8 | p[1]; }

[[noreturn]] void truncated(const char* what) {
  throw Error(ErrorCode::truncated_payload, std::string(what) + " payload ends inside its header");
}

ImageHeader png_header(std::span<const std::uint8_t> b) {
  // Signature (8), IHDR length (4), "IHDR" (4), width, height (4 each), bit depth, colour type.
  if (b.size() < 26) truncated("PNG");
  if (std::memcmp(b.data() + 12, "IHDR", 4) != 0) throw Error(ErrorCode::corrupt_payload, "PNG without IHDR");
  const std::uint32_t w = be32(b.data() + 16), h = be32(b.data() + 20);
  if (w == 0 || h == 0 || w > 0x7FFFFFFF || h > 0x7FFFFFFF) {
    throw Error(ErrorCode::corrupt_payload, "PNG declares an impossible size");
  }
  static constexpr int kChannelsOfColourType[7] = {1, 0, 3, 1, 2, 0, 4};
  const int colour_type = b[25];
  const int channels = colour_type <= 6 ? kChannelsOfColourType[colour_type] : 0;
  if (channels == 0) throw Error(ErrorCode::corrupt_payload, "PNG has an unknown colour type");
  return {ImageFormat::png, static_cast<int>(w), static_cast<int>(h), channels, b[24]};
}

bool is_start_of_frame(std::uint8_t marker) {
  return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
}

ImageHeader jpeg_header(std::span<const std::uint8_t> b) {
  std::size_t i = 2;
  while (true) {
    if (i + 4 > b.size()) truncated("JPEG");
    if (b[i] != 0xFF) throw Error(ErrorCode::corrupt_payload, "JPEG segment without a marker");
    const std::uint8_t marker = b[i + 1];
    if (marker == 0xFF) {  // fill byte
      ++i;
      continue;
    }
    if (marker == 0xD8 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {  // no length field
      i += 2;
      continue;
    }
    if (marker == 0xDA || marker == 0xD9) throw Error(ErrorCode::corrupt_payload, "JPEG without a frame header");
    const std::size_t length = static_cast<std::size_t>(be16(b.data() + i + 2));
    if (length < 2) throw Error(ErrorCode::corrupt_payload, "JPEG segment with a bad length");
    if (is_start_of_frame(marker)) {
      if (i + 10 > b.size()) truncated("JPEG");
      const int h = be16(b.data() + i + 5), w = be16(b.data() + i + 7);
      if (w == 0 || h == 0) throw Error(ErrorCode::corrupt_payload, "JPEG declares an empty image");
      return {ImageFormat::jpeg, w, h, b[i + 9], b[i + 4]};
    }
    i += 2 + length;
  }
}

}  // namespace

ImageHeader read_image_header(std::span<const std::uint8_t> b) {
  static constexpr std::uint8_t kPng[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  if (b.size() >= 8 && std::memcmp(b.data(), kPng, 8) == 0) return png_header(b);
  if (b.size() >= 2 && b[0] == 0xFF && b[1] == 0xD8) return jpeg_header(b);
  if (b.size() < 8)
    throw Error(ErrorCode::truncated_payload, "image payload of " + std::to_string(b.size()) + " bytes");
  throw Error(ErrorCode::corrupt_payload, "payload is neither PNG nor JPEG");
}

}  // namespace swoop
