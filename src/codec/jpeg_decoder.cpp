#include "codec/jpeg_decoder.h"

// clang-format off
#include <cstdio>  // jpeglib.h needs FILE and size_t first
#include <jpeglib.h>
#include <jerror.h>
// clang-format on

#include <csetjmp>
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

}  // namespace

cv::Mat decode_jpeg_bgr(std::span<const std::uint8_t> payload) {
  Decompressor d;
  if (!start(d, payload) || d.trap.warned) refuse(d.trap);
  if (d.info.output_components != 3) throw Error(ErrorCode::corrupt_payload, "JPEG payload is not colour");
  cv::Mat bgr(static_cast<int>(d.info.output_height), static_cast<int>(d.info.output_width), CV_8UC3);
  if (!read_rows(d, bgr.data, bgr.step[0]) || d.trap.warned) refuse(d.trap);
  return bgr;
}

}  // namespace swoop
