#pragma once
// One RGB-D frame as the camera publisher sends it, whatever produced it.

#include <opencv2/core.hpp>
#include <string>

#include "geometry/camera_intrinsics.h"

namespace swoop {

struct SourceFrame {
  std::string name;
  cv::Mat color_bgr;  // CV_8UC3
  cv::Mat depth;      // CV_16UC1
  CameraIntrinsics intrinsics;
};

}  // namespace swoop
