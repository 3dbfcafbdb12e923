#pragma once
// What every segmentation backend returns, and how the target is chosen among it.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "segmentation/detection.h"

namespace swoop {

// What the frame's depth says of an instance (object_measures.h); `measured` stays false until a segmenter
// measures it, or when no valid depth lies under its mask.
struct ObjectMeasures {
  bool measured = false;
  double extent_m = 0.0;       // largest robust 3-D extent of its points off the support planes
  double support_share = 0.0;  // of its valid depth, the share on a support plane (a floor, a table top)
};

struct Instance {
  std::string class_name;
  int class_id = -1;
  float score = 0.0f;           // in [0, 1]
  cv::Rect box_px;              // tight around the mask
  cv::Mat mask;                 // CV_8UC1 at the frame's full resolution, 255 on the instance
  double median_depth_m = 0.0;  // of the mask's valid depth, 0 when unknown
  // Why this instance cannot be planned on (a detection whose box holds no usable depth); empty when it can.
  // select_target never chooses such an instance.
  std::string mask_problem;
  bool plannable() const { return mask_problem.empty(); }
  // The normal of the plane the instance stands on (unit, camera frame, away from the support), when found.
  std::optional<Eigen::Vector3d> support_up_camera;
  ObjectMeasures measures;
  // For an instance from a detection: the detector's own box, and whether it was seen on this very frame (else on
  // an earlier one, detect-then-track: its place may be off by the motion since, its size still holds).
  std::optional<cv::Rect> detection_box_px;
  bool detection_on_this_frame = true;
};

enum class TargetPolicy {
  first,          // the first instance of the class, as the original did
  highest_score,  // the default
  nearest,        // smallest median depth
  largest,        // most mask pixels
};
inline constexpr EnumNames<TargetPolicy, 4> kTargetPolicyNames{{{{TargetPolicy::first, "first"},
                                                                 {TargetPolicy::highest_score, "highest_score"},
                                                                 {TargetPolicy::nearest, "nearest"},
                                                                 {TargetPolicy::largest, "largest"}}},
                                                               "target policy"};

// A detection's class, id and score on an instance whose mask is still to be found: empty, at `frame`'s size,
// its box the detection's.
Instance instance_of(const Detection& detection, const cv::Size& frame);

// Intersection over union of two binary masks (0 when both are empty).
double mask_iou(const cv::Mat& a, const cv::Mat& b);
// The best IoU of any instance's mask with `truth` (0 for none).
double best_mask_iou(const std::vector<Instance>& instances, const cv::Mat& truth);

// The median of the valid depths under a mask, in metres: depth CV_16UC1 in units of depth_scale_m_per_unit, or
// CV_32FC1 in metres; zero, NaN and infinite readings left out; 0 when none is valid.
double mask_median_depth_m(const cv::Mat& mask, const cv::Mat& depth, double depth_scale_m_per_unit = 1.0);

// True when `a` beats `b` under the policy.
bool better_target(const Instance& a, const Instance& b, TargetPolicy policy);

}  // namespace swoop
