#include "codec/jpeg_codec.h"

// clang-format off
#include <cstdio>  // jpeglib.h needs FILE and size_t first
#include <jpeglib.h>
#include <jerror.h>
// clang-format on

#include <csetjmp>
#include <cstdlib>
#include <string>

#include "core/error.h"

namespace swoop {

namespace {

// libjpeg reports through callbacks: a fatal error jumps back to the call that caught it; warnings are kept.
struct ErrorTrap {
  jpeg_error_mgr manager{};
  std::jmp_buf jump{};
  bool warned = false;
  bool ended_early = false;
  char first_message[JMSG_LENGTH_MAX] = {};
};

ErrorTrap& trap_of(j_common_ptr info) { return *reinterpret_cast<ErrorTrap*>(info->err); }

void keep_message(j_common_ptr info) {
  ErrorTrap& trap = trap_of(info);
  if (trap.first_message[0] == '\0') info->err->format_message(info, trap.first_message);
}

[[noreturn]] void on_error(j_common_ptr info) {
  keep_message(info);
  std::longjmp(trap_of(info).jump, 1);
}

void on_message(j_common_ptr info, int level) {
  if (level >= 0) return;  // trace messages
  ErrorTrap& trap = trap_of(info);
  trap.warned = true;
  trap.ended_early = trap.ended_early || info->err->msg_code == JWRN_JPEG_EOF;
  keep_message(info);
}

// The decompressor and its trap; no C++ object with a destructor lives between a setjmp and its longjmp.
struct Decompressor {
  jpeg_decompress_struct info{};
  ErrorTrap trap;
  bool created = false;
  ~Decompressor() {
    if (created) jpeg_destroy_decompress(&info);
  }
};

bool start(Decompressor& d, std::span<const std::uint8_t> payload) {
  d.info.err = jpeg_std_error(&d.trap.manager);
  d.trap.manager.error_exit = on_error;
  d.trap.manager.emit_message = on_message;
  if (setjmp(d.trap.jump)) return false;
  jpeg_create_decompress(&d.info);
  d.created = true;
  jpeg_mem_src(&d.info, payload.data(), static_cast<unsigned long>(payload.size()));
  jpeg_read_header(&d.info, TRUE);
  d.info.out_color_space = JCS_EXT_BGR;
  jpeg_start_decompress(&d.info);
  return true;
}

bool read_rows(Decompressor& d, std::uint8_t* out, std::size_t stride) {
  if (setjmp(d.trap.jump)) return false;
  while (d.info.output_scanline < d.info.output_height) {
    JSAMPROW row = out + d.info.output_scanline * stride;
    jpeg_read_scanlines(&d.info, &row, 1);
  }
  jpeg_finish_decompress(&d.info);
  return true;
}

[[noreturn]] void refuse(const ErrorTrap& trap) {
  const std::string why = std::string("JPEG payload refused: ") + trap.first_message;
  throw Error(trap.ended_early ? ErrorCode::truncated_payload : ErrorCode::corrupt_payload, why);
}

struct Compressor {
  jpeg_compress_struct info{};
  ErrorTrap trap;
  bool created = false;
  unsigned char* buffer = nullptr;  // libjpeg's, grown as it writes
  unsigned long size = 0;
  ~Compressor() {
    if (created) jpeg_destroy_compress(&info);
    std::free(buffer);
  }
};

bool compress(Compressor& c, const cv::Mat& bgr, int quality) {
  c.info.err = jpeg_std_error(&c.trap.manager);
  c.trap.manager.error_exit = on_error;
  if (setjmp(c.trap.jump)) return false;
  jpeg_create_compress(&c.info);
  c.created = true;
  jpeg_mem_dest(&c.info, &c.buffer, &c.size);
  c.info.image_width = static_cast<JDIMENSION>(bgr.cols);
  c.info.image_height = static_cast<JDIMENSION>(bgr.rows);
  c.info.input_components = 3;
  c.info.in_color_space = JCS_EXT_BGR;
  jpeg_set_defaults(&c.info);
  jpeg_set_quality(&c.info, quality, TRUE);  // baseline tables, as OpenCV
  jpeg_start_compress(&c.info, TRUE);
  while (c.info.next_scanline < c.info.image_height) {
    auto* row = const_cast<JSAMPROW>(bgr.ptr(static_cast<int>(c.info.next_scanline)));
    jpeg_write_scanlines(&c.info, &row, 1);
  }
  jpeg_finish_compress(&c.info);
  return true;
}

}  // namespace

std::vector<std::uint8_t> encode_jpeg_bgr(const cv::Mat& bgr, int quality) {
  if (bgr.type() != CV_8UC3 || bgr.empty()) {
    throw Error(ErrorCode::invalid_argument, "JPEG encoder takes a non-empty 8-bit 3-channel image");
  }
  if (quality < 1 || quality > 100) throw Error(ErrorCode::invalid_argument, "JPEG quality must be 1..100");
  Compressor c;
  if (!compress(c, bgr, quality)) {
    throw Error(ErrorCode::invalid_argument, std::string("JPEG encoder: ") + c.trap.first_message);
  }
  return {c.buffer, c.buffer + c.size};
}

cv::Mat decode_jpeg_bgr(std::span<const std::uint8_t> payload) {
  Decompressor d;
  if (!start(d, payload) || d.trap.warned) refuse(d.trap);
  if (d.info.output_components != 3) throw Error(ErrorCode::corrupt_payload, "JPEG payload is not colour");
  cv::Mat bgr(static_cast<int>(d.info.output_height), static_cast<int>(d.info.output_width), CV_8UC3);
  if (!read_rows(d, bgr.data, bgr.step[0]) || d.trap.warned) refuse(d.trap);
  return bgr;
}

}  // namespace swoop
