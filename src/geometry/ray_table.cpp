#include "geometry/ray_table.h"

namespace swoop {

RayTable::RayTable(const CameraIntrinsics& intrinsics) : intrinsics_(intrinsics) {
  validate(intrinsics_);
  rays_.reserve(static_cast<std::size_t>(intrinsics_.width_px) * intrinsics_.height_px);
  for (int v = 0; v < intrinsics_.height_px; ++v) {
    for (int u = 0; u < intrinsics_.width_px; ++u) rays_.push_back(pixel_to_ray(intrinsics_, {u, v}));
  }
}

}  // namespace swoop
