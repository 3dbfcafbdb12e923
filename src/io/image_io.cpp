#include "io/image_io.h"

#include <tiffio.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <opencv2/imgproc.hpp>

#include "codec/decode_limits.h"
#include "codec/image_header.h"
#include "codec/jpeg_codec.h"
#include "codec/png_codec.h"
#include "core/error.h"
#include "io/file_names.h"

namespace swoop {

namespace {

void require_file(const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error(ErrorCode::file_not_found, path + ": no such file");
  if (std::filesystem::is_directory(path)) throw Error(ErrorCode::unreadable_file, path + ": is a directory");
}

std::vector<std::uint8_t> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.eof() && in.fail()) throw Error(ErrorCode::unreadable_file, path + ": cannot be read");
  return bytes;
}

// TIFF's byte-order mark and magic number, read from the file's first four bytes: libtiff reads the rest itself.
bool is_tiff(const std::string& path) {
  char b[4] = {};
  std::ifstream(path, std::ios::binary).read(b, sizeof b);
  return (b[0] == 'I' && b[1] == 'I' && b[2] == 42 && b[3] == 0) ||
         (b[0] == 'M' && b[1] == 'M' && b[2] == 0 && b[3] == 42);
}

// What libtiff or libjpeg gave, turned into the pixels wanted, as PNGs are decoded.
cv::Mat to_pixels(cv::Mat image, PngPixels pixels) {
  if (pixels == PngPixels::bgr8) {
    if (image.depth() == CV_16U) image.convertTo(image, CV_8U, 1.0 / 256.0);
    if (image.channels() == 1) cv::cvtColor(image, image, cv::COLOR_GRAY2BGR);
    return image;
  }
  if (image.channels() == 3) cv::cvtColor(image, image, cv::COLOR_BGR2GRAY);
  return image;
}

struct TiffCloser {
  void operator()(TIFF* t) const { TIFFClose(t); }
};

// 8-bit TIFFs through libtiff's RGBA reader (any photometric, any compression); 16-bit and float grey by rows.
cv::Mat read_tiff(const std::string& path) {
  TIFFSetErrorHandler(nullptr);  // libtiff prints to stderr otherwise; a failure is thrown here instead
  TIFFSetWarningHandler(nullptr);
  const std::unique_ptr<TIFF, TiffCloser> tiff(TIFFOpen(path.c_str(), "r"));
  if (!tiff) throw Error(ErrorCode::unreadable_file, path + ": not a readable TIFF");
  std::uint32_t width = 0, height = 0;
  std::uint16_t bits = 8, samples = 1, format = SAMPLEFORMAT_UINT;
  TIFFGetField(tiff.get(), TIFFTAG_IMAGEWIDTH, &width);
  TIFFGetField(tiff.get(), TIFFTAG_IMAGELENGTH, &height);
  TIFFGetFieldDefaulted(tiff.get(), TIFFTAG_BITSPERSAMPLE, &bits);
  TIFFGetFieldDefaulted(tiff.get(), TIFFTAG_SAMPLESPERPIXEL, &samples);
  TIFFGetFieldDefaulted(tiff.get(), TIFFTAG_SAMPLEFORMAT, &format);
  require_within(static_cast<int>(width), static_cast<int>(height), DecodeLimits{}, "TIFF");
  const auto rows = static_cast<int>(height), cols = static_cast<int>(width);
  if (bits == 8) {
    cv::Mat rgba(rows, cols, CV_8UC4);
    if (!TIFFReadRGBAImageOriented(tiff.get(), width, height, reinterpret_cast<std::uint32_t*>(rgba.data),
                                   ORIENTATION_TOPLEFT, 0)) {
      throw Error(ErrorCode::unreadable_file, path + ": TIFF pixels do not decode");
    }
    cv::Mat bgr;
    cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
    return bgr;
  }
  const bool grey16 = bits == 16 && samples == 1 && format == SAMPLEFORMAT_UINT;
  const bool float32 = bits == 32 && samples == 1 && format == SAMPLEFORMAT_IEEEFP;
  if (!grey16 && !float32) {
    throw Error(ErrorCode::unsupported_format, path + ": TIFF of " + std::to_string(samples) + " x " +
                                                   std::to_string(bits) +
                                                   "-bit samples (8-bit, 16-bit grey or "
                                                   "float grey are read)");
  }
  cv::Mat image(rows, cols, grey16 ? CV_16UC1 : CV_32FC1);
  for (int y = 0; y < rows; ++y) {
    if (TIFFReadScanline(tiff.get(), image.ptr(y), static_cast<std::uint32_t>(y), 0) < 0) {
      throw Error(ErrorCode::unreadable_file, path + ": TIFF row " + std::to_string(y) + " does not decode");
    }
  }
  return image;
}

cv::Mat read_any(const std::string& path, PngPixels pixels) {
  require_file(path);
  if (is_tiff(path)) return to_pixels(read_tiff(path), pixels);
  const std::vector<std::uint8_t> bytes = file_bytes(path);
  try {
    const ImageHeader header = read_image_header(bytes);
    require_within(header.width_px, header.height_px, DecodeLimits{}, "image");
    if (header.format == ImageFormat::jpeg) return to_pixels(decode_jpeg_bgr(bytes), pixels);
    return decode_png(bytes, pixels);
  } catch (const Error& e) {
    throw Error(ErrorCode::unreadable_file, path + ": not a decodable PNG, JPEG or TIFF image (" + e.what() + ")");
  }
}

}  // namespace

cv::Mat read_color_image(const std::string& path) { return read_any(path, PngPixels::bgr8); }

cv::Mat read_depth_image(const std::string& path) {
  cv::Mat depth = read_any(path, PngPixels::grey_any_depth);
  if (depth.type() == CV_16UC1 || depth.type() == CV_32FC1) return depth;
  throw Error(ErrorCode::unsupported_format,
              path + ": depth must be a 16-bit single-channel image (or 32-bit float metres), this one is " +
                  std::to_string(depth.elemSize1() * 8) + "-bit with " + std::to_string(depth.channels()) +
                  " channel(s)");
}

cv::Mat read_mask_image(const std::string& path) {
  const cv::Mat mask = read_any(path, PngPixels::grey_any_depth);
  cv::Mat binary;
  cv::compare(mask, 0, binary, cv::CMP_GT);
  return binary;
}

void write_image(const std::string& path, const cv::Mat& image) {
  const std::string ext = lowercase_extension(path);
  std::vector<std::uint8_t> bytes;
  try {
    if (ext == ".png") {
      bytes = encode_png(image, 1);  // OpenCV's imwrite default: fast, still lossless
    } else if (ext == ".jpg" || ext == ".jpeg") {
      bytes = encode_jpeg_bgr(image, 95);
    } else {
      throw Error(ErrorCode::unsupported_format, "images are written as .png or .jpg");
    }
  } catch (const Error& e) {
    throw Error(e.code() == ErrorCode::unsupported_format ? e.code() : ErrorCode::invalid_argument,
                path + ": cannot write this image: " + e.what());
  }
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw Error(ErrorCode::unreadable_file, path + ": cannot write image (check the folder)");
}

}  // namespace swoop
