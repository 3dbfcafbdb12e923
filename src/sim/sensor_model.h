#pragma once
// The D455's depth and colour imperfections, applied to a noise-free render.
// Stereo depth noise grows with distance squared: sigma_z = z^2 * sigma_d /
// (f * B), from the disparity d = f B / z with a sub-pixel matching error
// sigma_d (Intel's D400 depth-quality white paper gives 0.08 px as typical);
// B is the D455's 95 mm baseline, f the depth focal length in pixels. Depth is
// quantised to the depth unit (1 mm); nothing is measured below the minimum or
// beyond the maximum range. Depth edges lose pixels (the two views disagree
// there) or get "flying" pixels between foreground and background. Colour gets
// Gaussian noise. Every draw comes from one seed.

#include <cstdint>
#include <opencv2/core.hpp>

#include "geometry/camera_intrinsics.h"

namespace swoop {

struct DepthSensorModel {
  double baseline_m = 0.095;
  double subpixel_sigma_px = 0.08;
  double min_range_m = 0.4;  // D455's minimum depth distance at 640x480 (about 0.4 m)
  double max_range_m = 6.0;
  double edge_step_m = 0.05;  // neighbours further apart than this make a depth edge
  double edge_missing = 0.5;  // share of edge pixels with no reading
  double edge_flying = 0.2;   // share of edge pixels with a depth between the two sides
  double color_sigma = 2.0;   // 8-bit levels
  double noise_scale = 1.0;   // multiplies sigma_d, edge shares and colour noise: 0 is a perfect sensor
};

struct SensedFrame {
  cv::Mat color_bgr;  // CV_8UC3
  cv::Mat depth;      // CV_16UC1 in the intrinsics' depth unit, 0 = no reading
};

// depth_m: CV_32FC1 metres (0: nothing); color_bgr: CV_8UC3.
SensedFrame sense(const cv::Mat& color_bgr, const cv::Mat& depth_m, const CameraIntrinsics& intrinsics,
                  const DepthSensorModel& model, std::uint32_t seed);

// The model's depth noise at `depth_m` for a camera of focal length `focal_px`.
double depth_sigma_m(const DepthSensorModel& model, double depth_m, double focal_px);

}  // namespace swoop
