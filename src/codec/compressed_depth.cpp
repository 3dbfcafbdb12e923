#include "codec/compressed_depth.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>

#include "codec/depth_codec.h"
#include "codec/little_endian.h"
#include "core/error.h"

namespace swoop {

namespace {

constexpr std::size_t kConfigHeaderBytes = 12;  // i32 format, f32 depthParam[2]
constexpr std::uint32_t kInverseDepth = 0;      // compressionFormat INV_DEPTH
constexpr std::size_t kRvlSizeBytes = 8;        // u32 columns, u32 rows

struct Layout {
  bool metres = false;  // 32FC1: quantised inverse depth
  CompressedDepthCodec codec = CompressedDepthCodec::png;
};

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

Layout layout_of(std::string_view format) {
  const std::size_t split = format.find(';');
  const std::string_view encoding = trimmed(format.substr(0, split));
  Layout layout;
  if (encoding == "32FC1") {
    layout.metres = true;
  } else if (encoding != "16UC1" && encoding != "mono16") {
    throw Error(ErrorCode::unsupported_format,
                "compressedDepth of encoding '" + std::string(encoding) + "' (16UC1, mono16 or 32FC1 expected)");
  }
  if (split == std::string_view::npos) return layout;  // the first versions: PNG, no compression named
  const std::string_view compression = trimmed(format.substr(split + 1));
  if (compression == "compressedDepth rvl") {
    layout.codec = CompressedDepthCodec::rvl;
  } else if (compression != "compressedDepth png" && compression != "compressedDepth") {
    throw Error(ErrorCode::unsupported_format, "compressedDepth format '" + std::string(format) +
                                                   "' (expected '<encoding>; compressedDepth png' or '... rvl')");
  }
  return layout;
}

// The inverse-depth quantisation, in float as the publisher computes it.
struct Quantisation {
  float a = 0.0f;
  float b = 0.0f;
};

Quantisation quantisation_for(const CompressedDepthOptions& options) {
  const auto z0 = static_cast<float>(options.depth_quantization);
  const float a = z0 * (z0 + 1.0f);
  return {a, 1.0f - a / static_cast<float>(options.depth_max_m)};
}

// Where the publisher's conversion to 16 bits would be undefined (no reading, beyond depth_max, too near
// for 16 bits) the value is 0: no reading.
cv::Mat quantised_inverse_depth(const cv::Mat& metres, const Quantisation& q, double depth_max_m) {
  cv::Mat out(metres.size(), CV_16UC1);
  for (int v = 0; v < metres.rows; ++v) {
    const float* in = metres.ptr<float>(v);
    auto* row = out.ptr<std::uint16_t>(v);
    for (int u = 0; u < metres.cols; ++u) {
      const float inverse = q.a / in[u] + q.b;
      const bool representable = in[u] > 0.0f && in[u] < depth_max_m && inverse < 65536.0f;
      row[u] = representable ? static_cast<std::uint16_t>(inverse) : std::uint16_t{0};
    }
  }
  return out;
}

cv::Mat metres_from_inverse(const cv::Mat& quantised, const Quantisation& q) {
  if (!std::isfinite(q.a) || !std::isfinite(q.b)) {
    throw Error(ErrorCode::corrupt_payload, "compressedDepth header has a quantisation that is not finite");
  }
  cv::Mat out(quantised.size(), CV_32FC1);
  for (int v = 0; v < quantised.rows; ++v) {
    const auto* in = quantised.ptr<std::uint16_t>(v);
    float* row = out.ptr<float>(v);
    for (int u = 0; u < quantised.cols; ++u) {
      row[u] = in[u] != 0 ? q.a / (static_cast<float>(in[u]) - q.b) : std::numeric_limits<float>::quiet_NaN();
    }
  }
  return out;
}

cv::Mat millimetres_within(const cv::Mat& depth, double depth_max_m) {
  const double most = std::clamp(depth_max_m * 1000.0, 0.0, 65535.0);
  const auto limit = static_cast<std::uint16_t>(most);
  cv::Mat out = depth.clone();
  out.setTo(0, out > limit);
  return out;
}

std::vector<std::uint8_t> compressed(const cv::Mat& pixels, const CompressedDepthOptions& options) {
  if (options.codec == CompressedDepthCodec::png) {
    return encode_depth(pixels, DepthCodec::png, {.png_level = options.png_level});
  }
  std::vector<std::uint8_t> out(kRvlSizeBytes);
  put_u32(out.data(), static_cast<std::uint32_t>(pixels.cols));
  put_u32(out.data() + 4, static_cast<std::uint32_t>(pixels.rows));
  const std::vector<std::uint8_t> words = encode_rvl_words(pixels);
  out.insert(out.end(), words.begin(), words.end());
  return out;
}

cv::Mat decompressed(std::span<const std::uint8_t> body, CompressedDepthCodec codec, const DecodeLimits& limits) {
  if (codec == CompressedDepthCodec::png) return decode_depth(body, DepthCodec::png, limits);
  if (body.size() < kRvlSizeBytes) throw Error(ErrorCode::truncated_payload, "compressedDepth RVL ends in its size");
  // Sizes beyond int are clamped, not wrapped, so that the size check sees them as too large.
  const auto declared = [&](std::size_t offset) {
    return static_cast<int>(std::min<std::uint32_t>(get_u32(body.data() + offset), INT_MAX));
  };
  return decode_rvl_words(body.subspan(kRvlSizeBytes), declared(0), declared(4), limits);
}

}  // namespace

CompressedDepthImage encode_compressed_depth(const cv::Mat& depth, const CompressedDepthOptions& options) {
  if (depth.empty() || (depth.type() != CV_16UC1 && depth.type() != CV_32FC1)) {
    throw Error(ErrorCode::invalid_argument, "compressedDepth takes a 16-bit or a 32-bit float single-channel image");
  }
  const bool metres = depth.type() == CV_32FC1;
  const Quantisation q = metres ? quantisation_for(options) : Quantisation{};
  const cv::Mat pixels =
      metres ? quantised_inverse_depth(depth, q, options.depth_max_m) : millimetres_within(depth, options.depth_max_m);
  CompressedDepthImage image;
  image.format = std::string(metres ? "32FC1" : "16UC1") + "; compressedDepth " +
                 (options.codec == CompressedDepthCodec::png ? "png" : "rvl");
  image.data.resize(kConfigHeaderBytes);
  put_u32(image.data.data(), kInverseDepth);
  put_f32(image.data.data() + 4, q.a);
  put_f32(image.data.data() + 8, q.b);
  const std::vector<std::uint8_t> body = compressed(pixels, options);
  image.data.insert(image.data.end(), body.begin(), body.end());
  return image;
}

cv::Mat decode_compressed_depth(std::string_view format, std::span<const std::uint8_t> data,
                                const DecodeLimits& limits) {
  const Layout layout = layout_of(format);
  if (data.size() <= kConfigHeaderBytes) {
    throw Error(ErrorCode::truncated_payload, "compressedDepth data ends within its 12-byte header");
  }
  // The header's format field is not read, as by image_transport itself: it only ever holds INV_DEPTH.
  const cv::Mat pixels = decompressed(data.subspan(kConfigHeaderBytes), layout.codec, limits);
  if (!layout.metres) return pixels;
  return metres_from_inverse(pixels, {get_f32(data.data() + 4), get_f32(data.data() + 8)});
}

}  // namespace swoop
