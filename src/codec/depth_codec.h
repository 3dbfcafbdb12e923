#pragma once
// Lossless depth codecs: PNG (what the original streamed), RVL (Wilson's
// run-length / variable-length codec for depth), and RVL followed by zstd.
// Decoders never trust their input: a truncated, corrupt, oversized or wrongly
// typed payload is a swoop::Error, never a crash, a hang or a read out of bounds.

#include <cstdint>
#include <opencv2/core.hpp>
#include <span>
#include <string>
#include <vector>

#include "codec/decode_limits.h"
#include "core/enum_names.h"

namespace swoop {

enum class DepthCodec { png, rvl, rvl_zstd };

inline constexpr EnumNames<DepthCodec, 3> kDepthCodecNames{
    {{{DepthCodec::png, "png"}, {DepthCodec::rvl, "rvl"}, {DepthCodec::rvl_zstd, "rvl_zstd"}}}, "depth codec"};

// zstd's fastest level (ZSTD_minCLevel() in zstd 1.5): no match search to speak of,
// Huffman-coded literals. RVL leaves few repeats for zstd to find; the gain is in the
// skew of its byte statistics, so on the real frames this level compresses better than
// level 1, at a third of its time (`swoop bench --codecs` shows both).
inline constexpr int kZstdFastestLevel = -131072;

struct DepthCodecOptions {
  int png_level = 2;  // the original's
  int zstd_level = kZstdFastestLevel;
};

// depth: CV_16UC1. Throws swoop::Error(invalid_argument) for other images.
std::vector<std::uint8_t> encode_depth(const cv::Mat& depth, DepthCodec codec, const DepthCodecOptions& options = {});
// Returns CV_16UC1.
cv::Mat decode_depth(std::span<const std::uint8_t> payload, DepthCodec codec, const DecodeLimits& limits = {});

// The RVL layer alone. Layout: "RVL1", width and height (u32 little-endian),
// a 32-bit checksum of the pixels, then the RVL words (u32 little-endian).
std::vector<std::uint8_t> encode_rvl(const cv::Mat& depth);
cv::Mat decode_rvl(std::span<const std::uint8_t> payload, const DecodeLimits& limits = {});

// The RVL words alone (no header, no checksum), as image_transport's compressedDepth carries them:
// byte for byte what its RvlCodec writes. The decoder is told the size; it throws like decode_rvl.
std::vector<std::uint8_t> encode_rvl_words(const cv::Mat& depth);
cv::Mat decode_rvl_words(std::span<const std::uint8_t> words, int width_px, int height_px,
                         const DecodeLimits& limits = {});

}  // namespace swoop
