#include "io/image_io.h"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace swoop {

namespace {

cv::Mat read_any(const std::string& path, int flags) {
  if (!std::filesystem::exists(path)) throw Error(ErrorCode::file_not_found, path + ": no such file");
  if (std::filesystem::is_directory(path)) throw Error(ErrorCode::unreadable_file, path + ": is a directory");
  cv::Mat image;
  try {
    image = cv::imread(path, flags);
  } catch (const cv::Exception&) {
    image.release();
  }
  if (image.empty())
    throw Error(ErrorCode::unreadable_file, path + ": not a decodable image (corrupt or unknown format)");
  return image;
}

}  // namespace

cv::Mat read_color_image(const std::string& path) { return read_any(path, cv::IMREAD_COLOR); }

cv::Mat read_depth_image(const std::string& path) {
  cv::Mat depth = read_any(path, cv::IMREAD_ANYDEPTH);
  if (depth.type() == CV_16UC1 || depth.type() == CV_32FC1) return depth;
  throw Error(ErrorCode::unsupported_format,
              path + ": depth must be a 16-bit single-channel image (or 32-bit float metres), this one is " +
                  std::to_string(depth.elemSize1() * 8) + "-bit with " + std::to_string(depth.channels()) +
                  " channel(s)");
}

cv::Mat read_mask_image(const std::string& path) {
  cv::Mat mask = read_any(path, cv::IMREAD_GRAYSCALE | cv::IMREAD_ANYDEPTH);
  cv::Mat binary;
  cv::compare(mask, 0, binary, cv::CMP_GT);
  return binary;
}

void write_image(const std::string& path, const cv::Mat& image) {
  bool written = false;
  try {
    written = cv::imwrite(path, image);
  } catch (const cv::Exception&) {
    written = false;
  }
  if (!written) throw Error(ErrorCode::unreadable_file, path + ": cannot write image (check the folder and extension)");
}

}  // namespace swoop
