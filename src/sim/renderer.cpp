#include "sim/renderer.h"

#include <cmath>

namespace swoop {

namespace {

const Eigen::Vector3d kLight = Eigen::Vector3d(-0.4, 0.3, 1.0).normalized();

cv::Vec3b shade(cv::Vec3b base, const Eigen::Vector3d& normal) {
  const double lambert = 0.35 + 0.65 * std::abs(normal.dot(kLight));
  return {static_cast<uchar>(base[0] * lambert), static_cast<uchar>(base[1] * lambert),
          static_cast<uchar>(base[2] * lambert)};
}

cv::Vec3b floor_colour(const Eigen::Vector3d& p) {
  const bool dark = (static_cast<int>(std::floor(p.x() * 10)) + static_cast<int>(std::floor(p.y() * 10))) % 2;
  const auto g = static_cast<uchar>(dark ? 110 : 150);
  return {g, g, static_cast<uchar>(std::min(255.0, g * 1.1))};
}

// The pixels an object can cover: its bounds' corners projected, plus a margin; the whole image when a corner
// lies behind the camera.
cv::Rect image_rect(const SceneObject& object, const CameraIntrinsics& k, const T_world_camera& world_from_camera) {
  const auto camera_from_world = world_from_camera.inverse();
  const cv::Rect image(0, 0, k.width_px, k.height_px);
  Eigen::Vector2d low(1e9, 1e9), high(-1e9, -1e9);
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d c = object.bounds.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner));
    const Eigen::Vector3d p = (camera_from_world * Position<WorldFrame>{c}).metres;
    if (p.z() < 0.05) return image;
    const Eigen::Vector2d px = project(k, p);
    low = low.cwiseMin(px);
    high = high.cwiseMax(px);
  }
  constexpr int kMargin = 3;  // distortion bends the box's edges between its corners
  const cv::Point from(static_cast<int>(std::floor(low.x())) - kMargin,
                       static_cast<int>(std::floor(low.y())) - kMargin);
  const cv::Point to(static_cast<int>(std::ceil(high.x())) + kMargin, static_cast<int>(std::ceil(high.y())) + kMargin);
  return cv::Rect(from, to) & image;
}

}  // namespace

cv::Mat RenderedFrame::instance_mask(std::size_t object_index) const {
  return instance_ids == static_cast<int>(object_index + 1);
}

RenderedFrame render(const Scene& scene, const CameraIntrinsics& k, const T_world_camera& world_from_camera) {
  return render(scene, *shared_ray_table(k), world_from_camera);
}

RenderedFrame render(const Scene& scene, const RayTable& rays, const T_world_camera& world_from_camera) {
  const CameraIntrinsics& k = rays.intrinsics();
  RenderedFrame f;
  f.color_bgr = cv::Mat(k.height_px, k.width_px, CV_8UC3, cv::Scalar(0, 0, 0));
  f.depth_m = cv::Mat::zeros(k.height_px, k.width_px, CV_32FC1);
  f.instance_ids = cv::Mat::zeros(k.height_px, k.width_px, CV_16UC1);
  const Eigen::Vector3d eye = world_from_camera.translation_m();
  std::vector<cv::Rect> rects;
  for (const SceneObject& o : scene.objects) rects.push_back(image_rect(o, k, world_from_camera));
  for (int v = 0; v < k.height_px; ++v) {
    for (int u = 0; u < k.width_px; ++u) {
      const Eigen::Vector2d& r = rays.ray(v * k.width_px + u);
      const Ray ray{eye, world_from_camera.rotate({r.x(), r.y(), 1.0})};  // t is the camera-frame depth
      std::optional<SurfaceHit> best;
      cv::Vec3b colour;
      int id = 0;
      if (scene.floor && ray.direction.z() < 0.0) {
        best = SurfaceHit{-eye.z() / ray.direction.z(), Eigen::Vector3d::UnitZ()};
        colour = floor_colour(eye + best->t * ray.direction);
      }
      for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        if (!rects[i].contains({u, v})) continue;
        const auto hit = scene.objects[i].intersect(ray);
        if (!hit || (best && hit->t >= best->t)) continue;
        best = hit;
        colour = scene.objects[i].color_bgr;
        id = static_cast<int>(i + 1);
      }
      if (!best) continue;
      f.color_bgr.at<cv::Vec3b>(v, u) = shade(colour, best->normal);
      f.depth_m.at<float>(v, u) = static_cast<float>(best->t);
      f.instance_ids.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(id);
    }
  }
  return f;
}

}  // namespace swoop
