#include "codec/color_codec.h"

#include "codec/image_header.h"
#include "codec/jpeg_codec.h"
#include "codec/png_codec.h"
#include "core/error.h"

namespace swoop {

std::vector<std::uint8_t> encode_color_jpeg(const cv::Mat& bgr, int quality) { return encode_jpeg_bgr(bgr, quality); }

cv::Mat decode_color(std::span<const std::uint8_t> payload, const DecodeLimits& limits) {
  const ImageHeader header = read_image_header(payload);
  require_within(header.width_px, header.height_px, limits, "colour payload");
  if (header.bits_per_channel != 8) throw Error(ErrorCode::corrupt_payload, "colour payload is not 8-bit");
  if (header.format == ImageFormat::jpeg) return decode_jpeg_bgr(payload);
  const cv::Mat bgr = decode_png(payload, PngPixels::bgr8);
  if (bgr.cols != header.width_px || bgr.rows != header.height_px) {
    throw Error(ErrorCode::corrupt_payload, "colour payload decodes to another size than it declares");
  }
  return bgr;
}

}  // namespace swoop
