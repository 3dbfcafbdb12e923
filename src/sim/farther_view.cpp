#include "sim/farther_view.h"

#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace swoop {

namespace {

// The image shrunk by `scale` about `centre` into a frame of its size filled with `fill`.
cv::Mat shrunk(const cv::Mat& image, double scale, const cv::Point2d& centre, int interpolation,
               const cv::Scalar& fill) {
  cv::Mat small;
  cv::resize(image, small, cv::Size(), scale, scale, interpolation);
  cv::Mat out(image.size(), image.type(), fill);
  const cv::Point at(cvRound(centre.x * (1 - scale)), cvRound(centre.y * (1 - scale)));
  const cv::Rect placed = cv::Rect(at, small.size()) & cv::Rect({0, 0}, image.size());
  small(cv::Rect({0, 0}, placed.size())).copyTo(out(placed));
  return out;
}

}  // namespace

FartherView seen_farther(const cv::Mat& color_bgr, const cv::Mat& depth, const cv::Mat& mask, const CameraIntrinsics& k,
                         double factor) {
  if (!(factor >= 1.0) || color_bgr.type() != CV_8UC3 || depth.type() != CV_16UC1 || color_bgr.size() != depth.size() ||
      (!mask.empty() && (mask.type() != CV_8UC1 || mask.size() != depth.size()))) {
    throw Error(ErrorCode::invalid_argument,
                "seen_farther takes a factor >= 1 and colour (8-bit, 3 channels), 16-bit depth and an optional "
                "8-bit mask of one size");
  }
  const double scale = 1.0 / factor;
  const cv::Point2d centre(k.cx_px, k.cy_px);
  FartherView v;
  // Averaging pixels by area is what a camera farther away does to colour.
  v.color_bgr = shrunk(color_bgr, scale, centre, cv::INTER_AREA, cv::Scalar(114, 114, 114));
  cv::Mat far_depth;
  depth.convertTo(far_depth, CV_32F, factor);
  far_depth.setTo(0, far_depth > 65535.0);
  shrunk(far_depth, scale, centre, cv::INTER_NEAREST, 0).convertTo(v.depth, CV_16U);
  if (!mask.empty()) v.mask = shrunk(mask, scale, centre, cv::INTER_NEAREST, 0);
  return v;
}

}  // namespace swoop
