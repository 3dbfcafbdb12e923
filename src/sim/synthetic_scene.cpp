#include "sim/synthetic_scene.h"

#include <cmath>
#include <limits>
#include <optional>
#include <random>

namespace swoop {

namespace {

constexpr double kNoHit = std::numeric_limits<double>::infinity();

struct Hit {
  double t = kNoHit;  // ray parameter; equals the camera-frame depth (the ray has z = 1)
  Eigen::Vector3d normal_world = Eigen::Vector3d::UnitZ();
  bool on_bottle = false;
};

struct Cylinder {
  Eigen::Vector2d axis_xy;  // the axis is vertical (world z)
  double radius_m;
  double height_m;
};

// Side and top cap of the cylinder standing on z = 0.
std::optional<Hit> intersect(const Cylinder& c, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  std::optional<Hit> best;
  const Eigen::Vector2d oc = o.head<2>() - c.axis_xy;
  const double a = d.head<2>().squaredNorm();
  const double b = 2.0 * oc.dot(d.head<2>());
  const double disc = b * b - 4.0 * a * (oc.squaredNorm() - c.radius_m * c.radius_m);
  if (a > 0.0 && disc >= 0.0) {
    const double t = (-b - std::sqrt(disc)) / (2.0 * a);
    const Eigen::Vector3d p = o + t * d;
    if (t > 0.0 && p.z() >= 0.0 && p.z() <= c.height_m) {
      Eigen::Vector3d n(p.x() - c.axis_xy.x(), p.y() - c.axis_xy.y(), 0.0);
      best = Hit{t, n.normalized(), true};
    }
  }
  if (d.z() != 0.0) {
    const double t = (c.height_m - o.z()) / d.z();
    const Eigen::Vector3d p = o + t * d;
    if (t > 0.0 && (p.head<2>() - c.axis_xy).norm() <= c.radius_m && (!best || t < best->t)) {
      best = Hit{t, Eigen::Vector3d::UnitZ(), true};
    }
  }
  return best;
}

std::optional<Hit> intersect_floor(const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  if (d.z() >= 0.0) return std::nullopt;
  return Hit{-o.z() / d.z(), Eigen::Vector3d::UnitZ(), false};
}

cv::Vec3b shade(const Hit& hit, const Eigen::Vector3d& p_world) {
  const Eigen::Vector3d light = Eigen::Vector3d(-0.4, 0.3, 1.0).normalized();
  const double lambert = 0.35 + 0.65 * std::max(0.0, std::abs(hit.normal_world.dot(light)));
  if (hit.on_bottle) {
    return cv::Vec3b(static_cast<uchar>(60 * lambert), static_cast<uchar>(170 * lambert),
                     static_cast<uchar>(40 * lambert));
  }
  // A 10 cm checkerboard gives the floor texture.
  const bool dark =
      (static_cast<int>(std::floor(p_world.x() * 10)) + static_cast<int>(std::floor(p_world.y() * 10))) % 2;
  const double base = dark ? 110 : 150;
  const auto g = static_cast<uchar>(base * lambert);
  return cv::Vec3b(g, g, static_cast<uchar>(std::min(255.0, g * 1.1)));
}

}  // namespace

SyntheticFrame render_bottle_scene(const SyntheticSceneConfig& config) {
  const CameraIntrinsics& k = config.intrinsics;
  SyntheticFrame frame;
  frame.intrinsics = k;
  frame.pose.position_m = {0.0, 0.0, config.drone_height_m};
  const T_body_camera body_from_cam = body_from_camera(config.mounting);
  const T_world_camera world_from_cam = world_from_body(frame.pose, config.pose_convention) * body_from_cam;
  const Eigen::Vector3d& eye = world_from_cam.translation_m();
  // The drone looks along world +x (yaw 0), so the bottle stands ahead of the camera on that line.
  const Cylinder bottle{
      {eye.x() + config.horizontal_distance_m, eye.y()}, config.bottle_radius_m, config.bottle_height_m};
  frame.bottle_center_world = {{bottle.axis_xy.x(), bottle.axis_xy.y(), 0.5 * bottle.height_m}};

  frame.color_bgr = cv::Mat(k.height_px, k.width_px, CV_8UC3, cv::Scalar(0, 0, 0));
  frame.depth = cv::Mat::zeros(k.height_px, k.width_px, CV_16UC1);
  frame.mask = cv::Mat::zeros(k.height_px, k.width_px, CV_8UC1);
  std::mt19937 rng(config.seed);
  std::normal_distribution<double> noise(0.0, config.depth_noise_m);
  const double max_units = std::numeric_limits<std::uint16_t>::max();
  for (int v = 0; v < k.height_px; ++v) {
    for (int u = 0; u < k.width_px; ++u) {
      const Eigen::Vector2d ray = pixel_to_ray(k, {u, v});
      const Eigen::Vector3d d = world_from_cam.rotate({ray.x(), ray.y(), 1.0});
      std::optional<Hit> hit = intersect(bottle, eye, d);
      if (!hit) hit = intersect_floor(eye, d);
      if (!hit) continue;
      frame.color_bgr.at<cv::Vec3b>(v, u) = shade(*hit, eye + hit->t * d);
      const double z = hit->t + (config.depth_noise_m > 0.0 ? noise(rng) : 0.0);
      const double units = std::round(z / k.depth_scale_m_per_unit);
      if (units > 0.0 && units <= max_units) frame.depth.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(units);
      if (hit->on_bottle) frame.mask.at<uchar>(v, u) = 255;
    }
  }
  return frame;
}

}  // namespace swoop
