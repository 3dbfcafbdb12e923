#include "segmentation/depth_components.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/label_sets.h"

namespace swoop {

bool DepthContinuity::continuous(float a, float b) const {
  return std::abs(a - b) < std::max(min_step_m, ratio * std::min(a, b));
}

DepthComponents depth_components(const cv::Mat& z, const cv::Mat& eligible, const cv::Rect& wanted,
                                 const DepthContinuity& continuity) {
  const cv::Rect region = wanted & cv::Rect(0, 0, z.cols, z.rows);
  DepthComponents out{cv::Mat(z.size(), CV_32SC1, cv::Scalar(-1)), 0};
  // Pass 1: provisional labels from the left and upper neighbours.
  LabelSets sets;
  for (int v = region.y; v < region.br().y; ++v) {
    const float* row = z.ptr<float>(v);
    const float* above = v > region.y ? z.ptr<float>(v - 1) : nullptr;
    const auto* ok = eligible.ptr<std::uint8_t>(v);
    auto* label = out.labels.ptr<std::int32_t>(v);
    const auto* label_above = above ? out.labels.ptr<std::int32_t>(v - 1) : nullptr;
    for (int u = region.x; u < region.br().x; ++u) {
      if (!ok[u] || row[u] <= 0.0f) continue;
      const bool left = u > region.x && label[u - 1] >= 0 && continuity.continuous(row[u], row[u - 1]);
      const bool up = above && label_above[u] >= 0 && continuity.continuous(row[u], above[u]);
      if (left && up) {
        label[u] = label[u - 1];
        sets.join(label[u - 1], label_above[u]);
      } else if (left) {
        label[u] = label[u - 1];
      } else if (up) {
        label[u] = label_above[u];
      } else {
        label[u] = sets.add();
      }
    }
  }
  // Pass 2: one compact label per set, numbered as first met.
  std::vector<std::int32_t> compact(sets.size(), -1);
  for (int v = region.y; v < region.br().y; ++v) {
    auto* label = out.labels.ptr<std::int32_t>(v);
    for (int u = region.x; u < region.br().x; ++u) {
      if (label[u] < 0) continue;
      std::int32_t& id = compact[static_cast<std::size_t>(sets.find(label[u]))];
      if (id < 0) id = out.count++;
      label[u] = id;
    }
  }
  return out;
}

}  // namespace swoop
