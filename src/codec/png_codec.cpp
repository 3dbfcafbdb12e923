#include "codec/png_codec.h"

#include <png.h>

#include <cstring>
#include <string>

#include "core/error.h"

namespace swoop {

namespace {

// libpng reports through callbacks: an error jumps back to the setjmp of the call that caught it.
struct Failure {
  bool ended_early = false;
  std::string message;
};

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  auto* failure = static_cast<Failure*>(png_get_error_ptr(png));
  if (failure->message.empty()) failure->message = message;
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}  // ancillary trouble (a bad gAMA, an sRGB mismatch): the pixels stand

struct Input {
  std::span<const std::uint8_t> bytes;
  std::size_t at = 0;
  Failure* failure;
};

void read_bytes(png_structp png, png_bytep out, png_size_t size) {
  auto* in = static_cast<Input*>(png_get_io_ptr(png));
  if (size > in->bytes.size() - in->at) {
    in->failure->ended_early = true;
    png_error(png, "PNG data ends early");
  }
  std::memcpy(out, in->bytes.data() + in->at, size);
  in->at += size;
}

struct Reader {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~Reader() { png_destroy_read_struct(&png, &info, nullptr); }
};

// The transforms that give OpenCV's pixels for the wanted kind.
void choose_transforms(png_structp png, png_infop info, PngPixels pixels) {
  const int type = png_get_color_type(png, info);
  const int depth = png_get_bit_depth(png, info);
  if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (type == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  png_set_strip_alpha(png);
  if (pixels == PngPixels::bgr8) {
    if (depth == 16) png_set_strip_16(png);
    png_set_gray_to_rgb(png);
    png_set_bgr(png);
    return;
  }
  if (type & PNG_COLOR_MASK_COLOR) png_set_rgb_to_gray(png, 1, 0.299, 0.587);  // OpenCV's weights
  if (depth == 16) png_set_swap(png);  // PNG is big-endian; cv::Mat holds this machine's order
}

// No C++ object with a destructor is made between the setjmp and a longjmp back to it.
bool decode_into(Reader& r, Input& in, PngPixels pixels, cv::Mat& out, std::vector<png_bytep>& rows) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_set_read_fn(r.png, &in, read_bytes);
  png_read_info(r.png, r.info);
  choose_transforms(r.png, r.info, pixels);
  png_read_update_info(r.png, r.info);
  const auto width = static_cast<int>(png_get_image_width(r.png, r.info));
  const auto height = static_cast<int>(png_get_image_height(r.png, r.info));
  const int channels = png_get_channels(r.png, r.info);
  const bool sixteen = png_get_bit_depth(r.png, r.info) == 16;
  out.create(height, width, CV_MAKETYPE(sixteen ? CV_16U : CV_8U, channels));
  rows.resize(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) rows[static_cast<std::size_t>(y)] = out.ptr(y);
  png_read_image(r.png, rows.data());
  png_read_end(r.png, nullptr);
  return true;
}

struct Writer {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~Writer() { png_destroy_write_struct(&png, &info); }
};

void append_bytes(png_structp png, png_bytep data, png_size_t size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + size);
}

bool encode_into(Writer& w, const cv::Mat& image, int level, std::vector<std::uint8_t>& out,
                 std::vector<png_bytep>& rows) {
  if (setjmp(png_jmpbuf(w.png))) return false;
  png_set_write_fn(w.png, &out, append_bytes, nullptr);
  png_set_filter(w.png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);  // OpenCV's choice: fast, and good on depth
  png_set_compression_level(w.png, level);
  const int channels = image.channels();
  const int type = channels == 1 ? PNG_COLOR_TYPE_GRAY : channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA;
  png_set_IHDR(w.png, w.info, static_cast<png_uint_32>(image.cols), static_cast<png_uint_32>(image.rows),
               image.depth() == CV_16U ? 16 : 8, type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE,
               PNG_FILTER_TYPE_BASE);
  png_write_info(w.png, w.info);
  if (image.depth() == CV_16U) png_set_swap(w.png);
  if (channels > 1) png_set_bgr(w.png);
  for (int y = 0; y < image.rows; ++y) rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(image.ptr(y));
  png_write_image(w.png, rows.data());
  png_write_end(w.png, nullptr);
  return true;
}

}  // namespace

cv::Mat decode_png(std::span<const std::uint8_t> payload, PngPixels pixels) {
  Failure failure;
  Reader r;
  r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &failure, on_error, on_warning);
  if (r.png) r.info = png_create_info_struct(r.png);
  if (!r.info) throw Error(ErrorCode::corrupt_payload, "PNG payload: libpng cannot start");
  Input in{payload, 0, &failure};
  cv::Mat out;
  std::vector<png_bytep> rows;
  if (!decode_into(r, in, pixels, out, rows)) {
    throw Error(failure.ended_early ? ErrorCode::truncated_payload : ErrorCode::corrupt_payload,
                "PNG payload refused: " + failure.message);
  }
  return out;
}

std::vector<std::uint8_t> encode_png(const cv::Mat& image, int compression_level) {
  const int type = image.type();
  if (image.empty() || (type != CV_8UC1 && type != CV_8UC3 && type != CV_8UC4 && type != CV_16UC1)) {
    throw Error(ErrorCode::invalid_argument, "PNG encoder takes 8-bit grey, BGR or BGRA, or 16-bit grey");
  }
  if (compression_level < 0 || compression_level > 9) {
    throw Error(ErrorCode::invalid_argument, "PNG compression level must be 0..9");
  }
  Failure failure;
  Writer w;
  w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &failure, on_error, on_warning);
  if (w.png) w.info = png_create_info_struct(w.png);
  if (!w.info) throw Error(ErrorCode::invalid_argument, "PNG encoder: libpng cannot start");
  std::vector<std::uint8_t> out;
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.rows));
  if (!encode_into(w, image, compression_level, out, rows)) {
    throw Error(ErrorCode::invalid_argument, "PNG encoder: " + failure.message);
  }
  return out;
}

}  // namespace swoop
