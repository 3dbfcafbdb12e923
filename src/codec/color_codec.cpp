#include "codec/color_codec.h"

#include <opencv2/imgcodecs.hpp>

#include "codec/image_header.h"
#include "codec/jpeg_decoder.h"
#include "core/error.h"

namespace swoop {

std::vector<std::uint8_t> encode_color_jpeg(const cv::Mat& bgr, int quality) {
  if (bgr.type() != CV_8UC3 || bgr.empty()) {
    throw Error(ErrorCode::invalid_argument, "colour codec takes a non-empty 8-bit 3-channel image");
  }
  if (quality < 1 || quality > 100) throw Error(ErrorCode::invalid_argument, "JPEG quality must be 1..100");
  std::vector<std::uint8_t> out;
  cv::imencode(".jpg", bgr, out, {cv::IMWRITE_JPEG_QUALITY, quality});
  return out;
}

cv::Mat decode_color(std::span<const std::uint8_t> payload, const DecodeLimits& limits) {
  const ImageHeader header = read_image_header(payload);
  require_within(header.width_px, header.height_px, limits, "colour payload");
  if (header.bits_per_channel != 8) throw Error(ErrorCode::corrupt_payload, "colour payload is not 8-bit");
  if (header.format == ImageFormat::jpeg) return decode_jpeg_bgr(payload);
  cv::Mat bgr;
  try {
    bgr = cv::imdecode(cv::Mat(1, static_cast<int>(payload.size()), CV_8UC1, const_cast<std::uint8_t*>(payload.data())),
                       cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    bgr.release();
  }
  if (bgr.empty()) throw Error(ErrorCode::corrupt_payload, "colour payload does not decode (truncated or corrupt)");
  if (bgr.cols != header.width_px || bgr.rows != header.height_px) {
    throw Error(ErrorCode::corrupt_payload, "colour payload decodes to another size than it declares");
  }
  return bgr;
}

}  // namespace swoop
