#pragma once
// Where the camera process gets its RGB-D frames when no RealSense is attached
// (librealsense is not in Debian 12): the built-in synthetic scene, a folder of
// colour/depth PNG pairs, or the real recordings of ../shared/data.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "geometry/camera_intrinsics.h"

namespace swoop {

struct SourceFrame {
  std::string name;
  cv::Mat color_bgr;  // CV_8UC3
  cv::Mat depth;      // CV_16UC1
  CameraIntrinsics intrinsics;
};

// "synthetic"     the built-in bottle scene (several depth-noise draws, cycled)
// "folder:DIR"    every NAME_color.png with its NAME_depth.png, in name order; DIR/intrinsics.json when
//                 present (Open3D layout or named fields), else the original's D455
// "data[:DIR]"    the RGB-D frames with colour in ../shared/data (or DIR), each with its own camera
// Throws swoop::Error: invalid_argument (unknown spec), file_not_found (no frames there), and the image
// readers' errors.
std::vector<SourceFrame> load_frame_source(const std::string& spec);

}  // namespace swoop
