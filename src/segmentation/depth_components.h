#pragma once
// Connected components of a depth image: neighbouring pixels (4-connected) join
// when their depths are continuous, so an object and the wall behind it, or two
// objects one behind the other, come apart even where they touch in the image.

#include <opencv2/core.hpp>

namespace swoop {

// Neighbours join when |dz| < max(min_step_m, ratio * z): a step allowance that grows with depth like the noise.
struct DepthContinuity {
  double ratio = 0.03;
  double min_step_m = 0.01;
  bool continuous(float a_m, float b_m) const;
};

struct DepthComponents {
  cv::Mat labels;  // CV_32SC1 at the depth's size: 0..count-1 in order of first pixel (row-major), -1 elsewhere
  int count = 0;
};

// depth_m: CV_32FC1, metres (0 = no reading); eligible: CV_8UC1 of the same size, nonzero where a pixel may be
// labelled. Only pixels inside `region` are labelled.
DepthComponents depth_components(const cv::Mat& depth_m, const cv::Mat& eligible, const cv::Rect& region,
                                 const DepthContinuity& continuity);

}  // namespace swoop
