#include "sim/synthetic_scene.h"

#include "sim/renderer.h"

namespace swoop {

SyntheticFrame render_bottle_scene(const SyntheticSceneConfig& config) {
  const CameraIntrinsics& k = config.intrinsics;
  SyntheticFrame frame;
  frame.intrinsics = k;
  frame.pose.position_m = {0.0, 0.0, config.drone_height_m};
  const T_world_camera world_from_cam = world_from_camera(frame.pose, config.mounting, config.pose_convention);
  const Eigen::Vector3d& eye = world_from_cam.translation_m();
  // The drone looks along world +x (yaw 0), so the bottle stands ahead of the camera on that line.
  const Eigen::Vector2d axis(eye.x() + config.horizontal_distance_m, eye.y());
  Scene scene;
  scene.objects.push_back(make_object(
      "bottle", {60, 170, 40},
      {std::make_shared<Frustum>(axis, 0.0, config.bottle_height_m, config.bottle_radius_m, config.bottle_radius_m)},
      0));
  frame.bottle_center_world = {{axis.x(), axis.y(), 0.5 * config.bottle_height_m}};

  const RenderedFrame rendered = render(scene, k, world_from_cam);
  frame.color_bgr = rendered.color_bgr;
  frame.mask = rendered.instance_mask(0);
  cv::Mat depth_m = rendered.depth_m.clone();
  if (config.depth_noise_m > 0.0) {
    cv::Mat noise(depth_m.size(), CV_32FC1);
    cv::RNG(config.seed).fill(noise, cv::RNG::NORMAL, 0.0, config.depth_noise_m);
    cv::add(depth_m, noise, depth_m, rendered.depth_m > 0);
  }
  depth_m.convertTo(frame.depth, CV_16UC1, 1.0 / k.depth_scale_m_per_unit);  // rounds and saturates
  frame.depth.setTo(0, rendered.depth_m <= 0);
  return frame;
}

}  // namespace swoop
