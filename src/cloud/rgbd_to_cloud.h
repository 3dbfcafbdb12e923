#pragma once
// Masked RGB-D frame -> cloud of the object's visible surface, in the camera frame.

#include <opencv2/core.hpp>

#include "cloud/point_cloud.h"
#include "geometry/ray_table.h"

namespace swoop {

// Depth readings outside [min_m, max_m] are rejected, as are zero and NaN ones.
struct DepthRange {
  double min_m = 0.0;
  double max_m = 3.0;  // the original's truncation distance
};

// Builds object clouds for one camera. The per-pixel rays (which undo the lens
// distortion) are computed once per process, at the first frame, not per frame
// (shared_ray_table): a planner that only ever plans on clouds never pays them.
class MaskedCloudBuilder {
 public:
  explicit MaskedCloudBuilder(const CameraIntrinsics& intrinsics, DepthRange range = {});

  // depth: CV_16UC1 in units of the depth scale, or CV_32FC1 in metres.
  // mask: CV_8UC1, non-zero on the object. color_bgr: CV_8UC3 or empty (no colours).
  // Reads only the mask's 8-pixel words that hold an object pixel. Throws
  // swoop::Error: size_mismatch, invalid_argument (pixel types), empty_mask, no_valid_depth.
  PointCloud build(const cv::Mat& depth, const cv::Mat& mask, const cv::Mat& color_bgr = cv::Mat()) const;

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  const DepthRange& range() const { return range_; }

  // Pixels [u_begin, u_end) of row v.
  struct MaskSpan {
    int v;
    int u_begin;
    int u_end;
  };

 private:
  template <class DepthT>
  void collect(const RayTable& rays, const cv::Mat& depth, const cv::Mat& mask, const cv::Mat& color,
               const std::vector<MaskSpan>& spans, PointCloud& out) const;

  CameraIntrinsics intrinsics_;
  DepthRange range_;
};

// Checks that depth, mask and colour agree with each other and with the intrinsics.
void check_frame_sizes(const CameraIntrinsics& intrinsics, const cv::Mat& depth, const cv::Mat& mask,
                       const cv::Mat& color_bgr);

}  // namespace swoop
