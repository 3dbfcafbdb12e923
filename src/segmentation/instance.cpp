#include "segmentation/instance.h"

#include <stdexcept>

namespace swoop {

std::string to_string(TargetPolicy policy) {
  switch (policy) {
    case TargetPolicy::first:
      return "first";
    case TargetPolicy::highest_score:
      return "highest_score";
    case TargetPolicy::nearest:
      return "nearest";
    case TargetPolicy::largest:
      return "largest";
  }
  return "highest_score";
}

TargetPolicy target_policy_from_string(const std::string& name) {
  for (TargetPolicy p :
       {TargetPolicy::first, TargetPolicy::highest_score, TargetPolicy::nearest, TargetPolicy::largest}) {
    if (to_string(p) == name) return p;
  }
  throw std::invalid_argument("unknown target policy '" + name +
                              "' (expected first, highest_score, nearest or largest)");
}

namespace {

// True when `a` beats `b` under the policy.
bool better(const Instance& a, const Instance& b, TargetPolicy policy) {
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

}  // namespace

std::optional<std::size_t> select_target(const std::vector<Instance>& instances, const std::string& class_name,
                                         TargetPolicy policy) {
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < instances.size(); ++i) {
    if (!class_name.empty() && instances[i].class_name != class_name) continue;
    if (!best || better(instances[i], instances[*best], policy)) best = i;
  }
  return best;
}

}  // namespace swoop
