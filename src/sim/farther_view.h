#pragma once
// A real frame as its camera would see the same scene from farther away: the
// test of a detector's range on real pixels rather than rendered ones.

#include <opencv2/core.hpp>

#include "geometry/camera_intrinsics.h"

namespace swoop {

struct FartherView {
  cv::Mat color_bgr;  // CV_8UC3
  cv::Mat depth;      // CV_16UC1 in the frame's depth units, 0 without a reading
  cv::Mat mask;       // CV_8UC1, the object's mask moved with it (empty when none was given)
};

// The scene `factor` times farther (factor >= 1): the image shrunk by 1 / factor about the principal point (colour
// by area, depth and mask by nearest neighbour), every depth multiplied by the factor (readings past the 16-bit
// range dropped), and grey without depth where the shrunk image leaves the frame empty. Throws
// swoop::Error(invalid_argument) for a factor below 1 or images of other types or sizes.
FartherView seen_farther(const cv::Mat& color_bgr, const cv::Mat& depth, const cv::Mat& mask,
                         const CameraIntrinsics& intrinsics, double factor);

}  // namespace swoop
