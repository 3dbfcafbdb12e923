#pragma once
// Simulated views for the segmentation tests: the original's D455 on a drone hovering 0.85 m up, facing the
// world origin from a distance and a lateral offset.

#include <cmath>

#include "geometry/mounting.h"
#include "segmentation/instance.h"
#include "sim/renderer.h"
#include "sim/scene.h"
#include "sim/sensor_model.h"

namespace swoop::test {

struct StandView {
  double distance_m, lateral_m;
};

// What the drone's camera sees at a view: the exact render (with instance masks) and the sensed frame.
inline SensedFrame seen_from(const Scene& scene, const StandView& view, RenderedFrame& frame, T_world_camera& camera,
                             std::uint32_t seed = 1) {
  const CameraIntrinsics k = d455_color_640x480();
  DronePose pose;
  pose.position_m = {-view.distance_m, view.lateral_m, 0.85};
  pose.attitude.yaw_rad = std::atan2(view.lateral_m, view.distance_m);  // under the default pose convention
  camera = world_from_camera(pose, CameraMounting{}, PoseConvention{});
  frame = render(scene, k, camera);
  return sense(frame.color_bgr, frame.depth_m, k, DepthSensorModel{}, seed);
}

// A camera looking straight down from `height_m` above (x, y), image x along world +x.
inline T_world_camera top_down(double height_m, double x_m = 0.0, double y_m = 0.0) {
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d(1, 0, 0);
  r.col(1) = Eigen::Vector3d(0, -1, 0);
  r.col(2) = Eigen::Vector3d(0, 0, -1);
  return T_world_camera(r, Eigen::Vector3d(x_m, y_m, height_m));
}

}  // namespace swoop::test
