#pragma once
// The real RGB-D recordings and clouds in ../shared/data (read in place, never
// copied): which files make up each frame, and with which camera model.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "geometry/camera_intrinsics.h"

namespace swoop {

// $SWOOP_DATA_DIR if set, else the folder configured at build time (../shared/data).
std::string default_data_dir();

struct RealFrameFiles {
  std::string name;
  std::string set;    // folder in the data directory
  std::string color;  // empty when the set has no colour image
  std::string depth;
  std::string mask;  // empty when the set has no object mask
  CameraIntrinsics intrinsics;
};

struct RealFrame {
  RealFrameFiles files;
  cv::Mat color_bgr;  // empty when there is none
  cv::Mat depth;
  cv::Mat mask;  // the object mask, or every pixel when the frame has none
  bool has_object_mask() const { return !files.mask.empty(); }
};

struct RealCloudFile {
  std::string name;
  std::string path;
  bool flipped_axes = false;  // saved by the original code with every axis negated
};

// Only frames whose files exist are listed; an absent data directory lists none.
std::vector<RealFrameFiles> real_rgbd_frames(const std::string& data_dir);
std::vector<RealFrameFiles> real_masked_frames(const std::string& data_dir);
std::vector<RealCloudFile> real_clouds(const std::string& data_dir);
RealFrame load_real_frame(const RealFrameFiles& files);

}  // namespace swoop
