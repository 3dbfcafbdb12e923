#pragma once
// The normalised ray (x/z, y/z) of every pixel of a camera, lens distortion
// undone once, so per-frame code deprojects with two multiplications.

#include <memory>
#include <vector>

#include "geometry/camera_intrinsics.h"

namespace swoop {

class RayTable {
 public:
  explicit RayTable(const CameraIntrinsics& intrinsics);  // throws std::invalid_argument for invalid intrinsics

  const Eigen::Vector2d& ray(int pixel_index) const { return rays_[static_cast<std::size_t>(pixel_index)]; }
  Eigen::Vector3d point_m(int pixel_index, double depth_m) const {
    const Eigen::Vector2d& r = ray(pixel_index);
    return {r.x() * depth_m, r.y() * depth_m, depth_m};
  }
  const CameraIntrinsics& intrinsics() const { return intrinsics_; }

 private:
  CameraIntrinsics intrinsics_;
  std::vector<Eigen::Vector2d> rays_;  // row-major
};

// The table of a camera, computed once per process (about 80 ms for a distorted 640x480 camera) and shared by
// every user of that camera; the tables of the last few cameras are kept. Thread-safe. Throws as RayTable.
std::shared_ptr<const RayTable> shared_ray_table(const CameraIntrinsics& intrinsics);

}  // namespace swoop
