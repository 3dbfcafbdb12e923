#pragma once
// Exact ray casting of a scene through the camera model (distortion
// included): colour with simple shading, true depth, and a ground-truth
// instance mask per object. The sensor's imperfections are added afterwards
// (sensor_model.h), so the same render can be seen with fresh noise.

#include <opencv2/core.hpp>

#include "geometry/camera_intrinsics.h"
#include "geometry/frames.h"
#include "geometry/ray_table.h"
#include "sim/scene.h"

namespace swoop {

struct RenderedFrame {
  cv::Mat color_bgr;     // CV_8UC3, shaded, noise-free
  cv::Mat depth_m;       // CV_32FC1, camera-frame z in metres, 0 where a ray meets nothing
  cv::Mat instance_ids;  // CV_16UC1: 0 floor or nothing, i + 1 where object i is seen
  cv::Mat instance_mask(std::size_t object_index) const;  // CV_8UC1, 255 on the object
};

RenderedFrame render(const Scene& scene, const CameraIntrinsics& intrinsics, const T_world_camera& world_from_camera);
// Many frames of one camera: its rays undistorted once.
RenderedFrame render(const Scene& scene, const RayTable& rays, const T_world_camera& world_from_camera);

}  // namespace swoop
