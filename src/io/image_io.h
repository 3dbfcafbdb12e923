#pragma once
// Image files in and out, each failure a swoop::Error naming the file.

#include <opencv2/core.hpp>
#include <string>

namespace swoop {

cv::Mat read_color_image(const std::string& path);  // CV_8UC3, BGR
cv::Mat read_depth_image(const std::string& path);  // CV_16UC1 (units), or CV_32FC1 (metres, from TIFF/EXR)
cv::Mat read_mask_image(const std::string& path);   // CV_8UC1, 255 on the object (any non-zero input pixel)
void write_image(const std::string& path, const cv::Mat& image);

}  // namespace swoop
