#include "geometry/ray_table.h"

#include <algorithm>
#include <mutex>

namespace swoop {

RayTable::RayTable(const CameraIntrinsics& intrinsics) : intrinsics_(intrinsics) {
  validate(intrinsics_);
  rays_.reserve(static_cast<std::size_t>(intrinsics_.width_px) * intrinsics_.height_px);
  for (int v = 0; v < intrinsics_.height_px; ++v) {
    for (int u = 0; u < intrinsics_.width_px; ++u) rays_.push_back(pixel_to_ray(intrinsics_, {u, v}));
  }
}

std::shared_ptr<const RayTable> shared_ray_table(const CameraIntrinsics& intrinsics) {
  static constexpr std::size_t kKept = 4;
  static std::mutex mutex;
  static std::vector<std::shared_ptr<const RayTable>> kept;
  const std::lock_guard lock(mutex);
  const auto same =
      std::find_if(kept.begin(), kept.end(), [&](const auto& t) { return t->intrinsics() == intrinsics; });
  if (same != kept.end()) return *same;
  if (kept.size() == kKept) kept.erase(kept.begin());
  kept.push_back(std::make_shared<const RayTable>(intrinsics));
  return kept.back();
}

}  // namespace swoop
