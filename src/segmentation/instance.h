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

// Index of the chosen instance among the plannable ones of `class_name` (any class when empty); nullopt when
// none.
std::optional<std::size_t> select_target(const std::vector<Instance>& instances, const std::string& class_name,
                                         TargetPolicy policy);

// Why the instances of `class_name` (any when empty) that cannot be planned on were left:
// "; bottle 2: no object in the depth of its box (...)" per instance; empty when none was left.
std::string unplannable_note(const std::vector<Instance>& instances, const std::string& class_name);

}  // namespace swoop
