#include "codec/depth_codec.h"

// For ZSTD_c_literalCompressionMode, stable in the zstd 1.5 that Debian 12 ships.
#define ZSTD_STATIC_LINKING_ONLY
#include <zstd.h>
#include <zstd_errors.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cstring>
#include <stdexcept>

#include "codec/image_header.h"
#include "codec/little_endian.h"
#include "codec/png_codec.h"
#include "core/enum_names.h"
#include "core/error.h"

namespace swoop {

namespace {

constexpr char kMagic[4] = {'R', 'V', 'L', '1'};
constexpr std::size_t kHeaderBytes = 16;

void require_depth(const cv::Mat& depth) {
  if (depth.type() != CV_16UC1 || depth.empty()) {
    throw Error(ErrorCode::invalid_argument, "depth codecs take a non-empty 16-bit single-channel image");
  }
}

// A fast 32-bit checksum of the pixels: four independent multiply-xor lanes over
// 64-bit words (CRC-32 through zlib cost more than the whole RVL encoding).
std::uint32_t checksum_of(const cv::Mat& depth) {
  constexpr std::uint64_t kPrime = 0x9E3779B185EBCA87ull;
  std::uint64_t lanes[4] = {1, 2, 3, 4};
  std::uint64_t tail = 0;
  for (int v = 0; v < depth.rows; ++v) {
    const auto* row = depth.ptr<std::uint8_t>(v);
    const std::size_t bytes = static_cast<std::size_t>(depth.cols) * sizeof(std::uint16_t);
    std::size_t i = 0;
    for (; i + 32 <= bytes; i += 32) {
      for (int lane = 0; lane < 4; ++lane) {
        std::uint64_t word;
        std::memcpy(&word, row + i + 8 * lane, 8);
        lanes[lane] = (lanes[lane] ^ word) * kPrime;
      }
    }
    for (; i < bytes; ++i) tail = (tail ^ row[i]) * kPrime;
  }
  std::uint64_t h = tail ^ static_cast<std::uint64_t>(depth.cols) << 32 ^ static_cast<std::uint64_t>(depth.rows);
  for (std::uint64_t lane : lanes) h = (h ^ (lane >> 29) ^ lane) * kPrime;
  return static_cast<std::uint32_t>(h ^ (h >> 32));
}

// Wilson's variable-length code: 3 payload bits per nibble, the fourth bit says "more";
// the low bits go first. Values below 512 (most depth deltas) take their whole code
// from this table: the nibbles in stream order and their count in bits.
struct SmallCode {
  std::uint16_t nibbles = 0;
  std::uint16_t bits = 0;
};

constexpr std::array<SmallCode, 512> make_small_codes() {
  std::array<SmallCode, 512> codes{};
  for (std::uint32_t v = 0; v < codes.size(); ++v) {
    std::uint32_t rest = v, nibbles = 0, count = 0;
    do {
      std::uint32_t nibble = rest & 0x7u;
      rest >>= 3;
      if (rest) nibble |= 0x8u;
      nibbles = nibbles << 4 | nibble;
      ++count;
    } while (rest);
    codes[v] = {static_cast<std::uint16_t>(nibbles), static_cast<std::uint16_t>(4 * count)};
  }
  return codes;
}

constexpr std::array<SmallCode, 512> kSmallCodes = make_small_codes();

// Nibbles fill 32-bit words from the top, stored little-endian, through a 64-bit
// accumulator. Two small codes (at most 24 bits) go in with one check for a full
// word: the check's branch is what the encoder's time goes to.
class NibbleWriter {
 public:
  // out must have room for every nibble put (see rvl_bound_bytes).
  explicit NibbleWriter(std::uint8_t* out) : next_(out) {}
  void put_pair(std::uint32_t first, std::uint32_t second) {
    if ((first | second) >= kSmallCodes.size()) {
      put(first);
      put(second);
      return;
    }
    const SmallCode a = kSmallCodes[first], b = kSmallCodes[second];
    append(std::uint32_t{a.nibbles} << b.bits | b.nibbles, a.bits + b.bits);
  }
  void put(std::uint32_t value) {
    if (value < kSmallCodes.size()) {
      const SmallCode code = kSmallCodes[value];
      append(code.nibbles, code.bits);
      return;
    }
    do {
      std::uint32_t nibble = value & 0x7u;
      value >>= 3;
      if (value) nibble |= 0x8u;
      append(nibble, 4);
    } while (value);
  }
  // Pads the last word with zero nibbles; returns one past the last byte written.
  std::uint8_t* finish() {
    if (bits_ > 0) store(static_cast<std::uint32_t>(accumulator_ << (32 - bits_)));
    bits_ = 0;
    return next_;
  }

 private:
  // bits_ < 32 before, at most 24 more: the accumulator never overflows.
  void append(std::uint32_t nibbles, unsigned bits) {
    accumulator_ = accumulator_ << bits | nibbles;
    bits_ += bits;
    if (bits_ >= 32) {
      bits_ -= 32;
      store(static_cast<std::uint32_t>(accumulator_ >> bits_));
    }
  }
  void store(std::uint32_t word) {
    put_u32(next_, word);
    next_ += 4;
  }
  std::uint8_t* next_;
  std::uint64_t accumulator_ = 0;
  unsigned bits_ = 0;
};

class NibbleReader {
 public:
  NibbleReader(const std::uint8_t* begin, const std::uint8_t* end) : next_(begin), end_(end) {}
  std::uint32_t get() {
    std::uint32_t value = 0;
    for (int shift = 0;; shift += 3) {
      if (shift > 30) throw Error(ErrorCode::corrupt_payload, "RVL payload has a run-on number");
      const std::uint32_t nibble = take();
      value |= (nibble & 0x7u) << shift;
      if (!(nibble & 0x8u)) return value;
    }
  }

 private:
  std::uint32_t take() {
    if (nibbles_ == 0) {
      if (end_ - next_ < 4) throw Error(ErrorCode::truncated_payload, "RVL payload ends early");
      word_ = get_u32(next_);
      next_ += 4;
      nibbles_ = 8;
    }
    const std::uint32_t nibble = word_ >> 28;
    word_ <<= 4;
    --nibbles_;
    return nibble;
  }
  const std::uint8_t* next_;
  const std::uint8_t* end_;
  std::uint32_t word_ = 0;
  int nibbles_ = 0;
};

std::uint32_t zigzag(int delta) { return static_cast<std::uint32_t>((delta << 1) ^ (delta >> 31)); }
int unzigzag(std::uint32_t v) { return static_cast<int>(v >> 1) ^ -static_cast<int>(v & 1u); }

// Each outer step of the encoder covers at least one pixel and spends at most one
// nibble per pixel on its two counts (plus one on a leading empty count and one on a
// trailing one) and at most 6 on each value (a zigzagged 16-bit delta has 17 bits).
std::size_t rvl_bound_bytes(std::size_t pixels) { return kHeaderBytes + (7 * pixels + 2) / 2 + 8; }

// Four pixels at a time through the (often long) runs of missing depth.
std::size_t skip_zeros(const std::uint16_t* p, std::size_t i, std::size_t n) {
  for (std::uint64_t four; i + 4 <= n; i += 4) {
    std::memcpy(&four, p + i, sizeof four);
    if (four != 0) break;
  }
  while (i < n && p[i] == 0) ++i;
  return i;
}

// Wilson's RVL: alternating counts of zeros and of values, each value as the zigzagged
// delta from the previous value; everything goes in pairs (see NibbleWriter).
void write_runs(const std::uint16_t* p, std::size_t n, NibbleWriter& writer) {
  int previous = 0;
  for (std::size_t i = 0; i < n;) {
    const std::size_t zeros_start = i;
    i = skip_zeros(p, i, n);
    const std::size_t values_start = i;
    while (i < n && p[i] != 0) ++i;
    writer.put_pair(static_cast<std::uint32_t>(values_start - zeros_start),
                    static_cast<std::uint32_t>(i - values_start));
    std::size_t k = values_start;
    for (; k + 1 < i; k += 2) {
      writer.put_pair(zigzag(p[k] - previous), zigzag(p[k + 1] - p[k]));
      previous = p[k + 1];
    }
    if (k < i) {
      writer.put(zigzag(p[k] - previous));
      previous = p[k];
    }
  }
}

// The encoder writes into one buffer per thread, sized once for the largest image
// it has seen: a fresh megabyte per frame would cost more in page faults than the encoding.
std::span<const std::uint8_t> encode_rvl_into_scratch(const cv::Mat& depth) {
  require_depth(depth);
  const cv::Mat pixels = depth.isContinuous() ? depth : depth.clone();
  thread_local std::vector<std::uint8_t> scratch;
  if (scratch.size() < rvl_bound_bytes(pixels.total())) scratch.resize(rvl_bound_bytes(pixels.total()));
  std::memcpy(scratch.data(), kMagic, 4);
  put_u32(scratch.data() + 4, static_cast<std::uint32_t>(pixels.cols));
  put_u32(scratch.data() + 8, static_cast<std::uint32_t>(pixels.rows));
  put_u32(scratch.data() + 12, checksum_of(pixels));
  NibbleWriter writer(scratch.data() + kHeaderBytes);
  write_runs(pixels.ptr<std::uint16_t>(), pixels.total(), writer);
  return {scratch.data(), static_cast<std::size_t>(writer.finish() - scratch.data())};
}

void read_runs(std::span<const std::uint8_t> words, cv::Mat& depth) {
  auto* p = depth.ptr<std::uint16_t>();
  const std::size_t n = depth.total();
  NibbleReader reader(words.data(), words.data() + words.size());
  int previous = 0;
  for (std::size_t i = 0; i < n;) {
    const std::uint32_t zeros = reader.get();
    if (zeros > n - i) throw Error(ErrorCode::corrupt_payload, "RVL zero run passes the end of the image");
    std::fill(p + i, p + i + zeros, std::uint16_t{0});
    i += zeros;
    const std::uint32_t nonzeros = reader.get();
    if (nonzeros > n - i) throw Error(ErrorCode::corrupt_payload, "RVL value run passes the end of the image");
    for (std::uint32_t k = 0; k < nonzeros; ++k, ++i) {
      previous += unzigzag(reader.get());
      if (previous <= 0 || previous > 0xFFFF) throw Error(ErrorCode::corrupt_payload, "RVL value out of range");
      p[i] = static_cast<std::uint16_t>(previous);
    }
  }
}

}  // namespace

std::vector<std::uint8_t> encode_rvl_words(const cv::Mat& depth) {
  const std::span<const std::uint8_t> rvl = encode_rvl_into_scratch(depth);
  return {rvl.begin() + kHeaderBytes, rvl.end()};
}

cv::Mat decode_rvl_words(std::span<const std::uint8_t> words, int width_px, int height_px,
                         const DecodeLimits& limits) {
  require_within(width_px, height_px, limits, "RVL payload");
  cv::Mat depth(height_px, width_px, CV_16UC1);
  read_runs(words, depth);
  return depth;
}

std::vector<std::uint8_t> encode_rvl(const cv::Mat& depth) {
  const std::span<const std::uint8_t> rvl = encode_rvl_into_scratch(depth);
  return {rvl.begin(), rvl.end()};
}

cv::Mat decode_rvl(std::span<const std::uint8_t> payload, const DecodeLimits& limits) {
  if (payload.size() < kHeaderBytes) throw Error(ErrorCode::truncated_payload, "RVL payload shorter than its header");
  if (std::memcmp(payload.data(), kMagic, 4) != 0) throw Error(ErrorCode::corrupt_payload, "not an RVL payload");
  // Sizes beyond int are clamped, not wrapped, so that the one size check sees them as too large.
  const auto declared = [&](std::size_t offset) {
    return static_cast<int>(std::min<std::uint32_t>(get_u32(payload.data() + offset), INT_MAX));
  };
  const cv::Mat depth = decode_rvl_words(payload.subspan(kHeaderBytes), declared(4), declared(8), limits);
  if (checksum_of(depth) != get_u32(payload.data() + 12)) {
    throw Error(ErrorCode::corrupt_payload, "RVL payload fails its checksum");
  }
  return depth;
}

namespace {

// zstd contexts are costly to set up, so each thread keeps one of each.
struct ZstdContexts {
  ZSTD_CCtx* compress = ZSTD_createCCtx();
  ZSTD_DCtx* decompress = ZSTD_createDCtx();
  ~ZstdContexts() {
    ZSTD_freeCCtx(compress);
    ZSTD_freeDCtx(decompress);
  }
};

ZstdContexts& zstd_contexts() {
  thread_local ZstdContexts contexts;
  return contexts;
}

// Literals are Huffman-coded at every level: at zstd's negative levels they would
// otherwise be stored raw, and on RVL bytes that is where all the gain is.
std::vector<std::uint8_t> zstd_compress(std::span<const std::uint8_t> in, int level) {
  ZSTD_CCtx* context = zstd_contexts().compress;
  const auto check = [](std::size_t result) {
    if (ZSTD_isError(result)) {
      throw Error(ErrorCode::invalid_argument, std::string("zstd: ") + ZSTD_getErrorName(result));
    }
    return result;
  };
  check(ZSTD_CCtx_reset(context, ZSTD_reset_session_and_parameters));
  check(ZSTD_CCtx_setParameter(context, ZSTD_c_compressionLevel, level));
  check(ZSTD_CCtx_setParameter(context, ZSTD_c_literalCompressionMode, ZSTD_ps_enable));
  std::vector<std::uint8_t> out(ZSTD_compressBound(in.size()));
  out.resize(check(ZSTD_compress2(context, out.data(), out.size(), in.data(), in.size())));
  return out;
}

std::vector<std::uint8_t> zstd_decompress(std::span<const std::uint8_t> in, const DecodeLimits& limits) {
  const unsigned long long declared = ZSTD_getFrameContentSize(in.data(), in.size());
  if (declared == ZSTD_CONTENTSIZE_ERROR) throw Error(ErrorCode::corrupt_payload, "not a zstd frame");
  if (declared == ZSTD_CONTENTSIZE_UNKNOWN) throw Error(ErrorCode::corrupt_payload, "zstd frame without a size");
  // RVL never needs more than 4 bytes per pixel plus its header.
  const auto limit = static_cast<unsigned long long>(limits.max_width_px) * limits.max_height_px * 4 + 64;
  if (declared > limit) throw Error(ErrorCode::oversized_payload, "zstd frame declares more bytes than the limit");
  std::vector<std::uint8_t> out(static_cast<std::size_t>(declared));
  const std::size_t size =
      ZSTD_decompressDCtx(zstd_contexts().decompress, out.data(), out.size(), in.data(), in.size());
  if (ZSTD_isError(size)) {
    const bool truncated = ZSTD_getErrorCode(size) == ZSTD_error_srcSize_wrong;
    throw Error(truncated ? ErrorCode::truncated_payload : ErrorCode::corrupt_payload,
                std::string("zstd: ") + ZSTD_getErrorName(size));
  }
  out.resize(size);
  return out;
}

cv::Mat decode_png_depth(std::span<const std::uint8_t> payload, const DecodeLimits& limits) {
  const ImageHeader header = read_image_header(payload);
  if (header.format != ImageFormat::png) throw Error(ErrorCode::corrupt_payload, "not a PNG payload");
  require_within(header.width_px, header.height_px, limits, "PNG payload");
  if (header.bits_per_channel != 16 || header.channels != 1) {
    throw Error(ErrorCode::corrupt_payload, "PNG depth must be 16-bit greyscale");
  }
  return decode_png(payload, PngPixels::grey_any_depth);
}

}  // namespace

std::vector<std::uint8_t> encode_depth(const cv::Mat& depth, DepthCodec codec, const DepthCodecOptions& options) {
  require_depth(depth);
  switch (codec) {
    case DepthCodec::png:
      return encode_png(depth, options.png_level);
    case DepthCodec::rvl:
      return encode_rvl(depth);
    case DepthCodec::rvl_zstd:
      return zstd_compress(encode_rvl_into_scratch(depth), options.zstd_level);
  }
  return {};
}

cv::Mat decode_depth(std::span<const std::uint8_t> payload, DepthCodec codec, const DecodeLimits& limits) {
  switch (codec) {
    case DepthCodec::png:
      return decode_png_depth(payload, limits);
    case DepthCodec::rvl:
      return decode_rvl(payload, limits);
    case DepthCodec::rvl_zstd: {
      const std::vector<std::uint8_t> rvl = zstd_decompress(payload, limits);
      return decode_rvl(rvl, limits);
    }
  }
  return {};
}

}  // namespace swoop
