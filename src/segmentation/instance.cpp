#include "segmentation/instance.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/enum_names.h"

namespace swoop {

bool better_target(const Instance& a, const Instance& b, TargetPolicy policy) {
  switch (policy) {
    case TargetPolicy::first:
      return false;
    case TargetPolicy::highest_score:
      return a.score > b.score;
    case TargetPolicy::nearest:
      return a.median_depth_m > 0.0 && (b.median_depth_m <= 0.0 || a.median_depth_m < b.median_depth_m);
    case TargetPolicy::largest:
      return cv::countNonZero(a.mask) > cv::countNonZero(b.mask);
  }
  return false;
}

Instance instance_of(const Detection& d, const cv::Size& frame) {
  Instance inst;
  inst.class_name = d.class_name;
  inst.class_id = d.class_id;
  inst.score = d.score;
  inst.box_px = d.box_px;
  inst.mask = cv::Mat::zeros(frame, CV_8UC1);
  inst.detection_box_px = d.box_px;
  return inst;
}

double mask_iou(const cv::Mat& a, const cv::Mat& b) {
  return static_cast<double>(cv::countNonZero(a & b)) / std::max(1, cv::countNonZero(a | b));
}

double best_mask_iou(const std::vector<Instance>& instances, const cv::Mat& truth) {
  double best = 0.0;
  for (const Instance& i : instances) best = std::max(best, mask_iou(i.mask, truth));
  return best;
}

double mask_median_depth_m(const cv::Mat& mask, const cv::Mat& depth, double depth_scale_m_per_unit) {
  const bool units = depth.type() == CV_16UC1;
  const cv::Rect box = cv::boundingRect(mask);
  std::vector<double> values;
  for (int v = box.y; v < box.br().y; ++v) {
    const auto* in = mask.ptr<std::uint8_t>(v);
    for (int u = box.x; u < box.br().x; ++u) {
      if (!in[u]) continue;
      const double z = units ? depth.at<std::uint16_t>(v, u) * depth_scale_m_per_unit : depth.at<float>(v, u);
      if (z > 0.0 && std::isfinite(z)) values.push_back(z);
    }
  }
  if (values.empty()) return 0.0;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2), values.end());
  return values[values.size() / 2];
}

}  // namespace swoop
