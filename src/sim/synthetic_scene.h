#pragma once
// A synthetic D455 frame with ground truth: a bottle-sized upright cylinder on a
// floor, seen by the original's camera mounting on a hovering drone. Rendered
// by exact ray casting through the camera model (distortion included), so the
// built-in demo and the tests need no data files.

#include <cstdint>
#include <opencv2/core.hpp>

#include "geometry/camera_intrinsics.h"
#include "geometry/mounting.h"

namespace swoop {

struct SyntheticSceneConfig {
  double horizontal_distance_m = 1.2;  // camera to the bottle's axis, along the drone's heading
  double drone_height_m = 0.85;        // above the floor (world z = 0)
  double bottle_radius_m = 0.035;
  double bottle_height_m = 0.22;
  double depth_noise_m = 0.0;  // Gaussian, before rounding to the depth unit
  std::uint32_t seed = 1;
  CameraIntrinsics intrinsics = d455_color_640x480();
  CameraMounting mounting;
  PoseConvention pose_convention;
};

struct SyntheticFrame {
  cv::Mat color_bgr;  // CV_8UC3
  cv::Mat depth;      // CV_16UC1, in units of intrinsics.depth_scale_m_per_unit, 0 = no reading
  cv::Mat mask;       // CV_8UC1, 255 where the bottle is seen
  CameraIntrinsics intrinsics;
  DronePose pose;
  Position<WorldFrame> bottle_center_world;  // centre of the cylinder's volume
};

SyntheticFrame render_bottle_scene(const SyntheticSceneConfig& config = {});

}  // namespace swoop
