#include "geometry/camera_intrinsics.h"

#include <cmath>
#include <stdexcept>

#include "core/enum_names.h"

namespace swoop {

void validate(const CameraIntrinsics& k) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("invalid intrinsics: ") + what);
  };
  require(k.width_px > 0 && k.height_px > 0, "width and height must be positive");
  require(std::isfinite(k.fx_px) && k.fx_px > 0.0, "fx must be positive and finite");
  require(std::isfinite(k.fy_px) && k.fy_px > 0.0, "fy must be positive and finite");
  require(std::isfinite(k.cx_px) && std::isfinite(k.cy_px), "cx and cy must be finite");
  require(std::isfinite(k.depth_scale_m_per_unit) && k.depth_scale_m_per_unit > 0.0,
          "depth scale must be positive and finite");
  for (double c : k.coeffs) require(std::isfinite(c), "distortion coefficients must be finite");
}

CameraIntrinsics d455_color_640x480() {
  CameraIntrinsics k;
  k.width_px = 640;
  k.height_px = 480;
  k.fx_px = 384.879;
  k.fy_px = 384.372;
  k.cx_px = 323.432;
  k.cy_px = 242.815;
  k.depth_scale_m_per_unit = 0.001;
  k.distortion = Distortion::inverse_brown_conrady;
  k.coeffs = {-0.053769, 0.0673601, -0.000281265, 0.000637035, -0.0215778};
  return k;
}

namespace {

double radial_factor(const std::array<double, 5>& c, double r2) { return 1.0 + ((c[4] * r2 + c[1]) * r2 + c[0]) * r2; }

// librealsense runs a fixed ten iterations; so do we, for identical results.
constexpr int kUndistortIterations = 10;

Eigen::Vector2d undistort_inverse_brown_conrady(const std::array<double, 5>& c, Eigen::Vector2d ray) {
  const Eigen::Vector2d observed = ray;
  for (int i = 0; i < kUndistortIterations; ++i) {
    const double r2 = ray.squaredNorm();
    const double icdist = 1.0 / radial_factor(c, r2);
    const double xq = ray.x() / icdist;
    const double yq = ray.y() / icdist;
    const double dx = 2 * c[2] * xq * yq + c[3] * (r2 + 2 * xq * xq);
    const double dy = 2 * c[3] * xq * yq + c[2] * (r2 + 2 * yq * yq);
    ray = Eigen::Vector2d((observed.x() - dx) * icdist, (observed.y() - dy) * icdist);
  }
  return ray;
}

Eigen::Vector2d undistort_brown_conrady(const std::array<double, 5>& c, Eigen::Vector2d ray) {
  const Eigen::Vector2d observed = ray;
  for (int i = 0; i < kUndistortIterations; ++i) {
    const double r2 = ray.squaredNorm();
    const double icdist = 1.0 / radial_factor(c, r2);
    const double dx = 2 * c[2] * ray.x() * ray.y() + c[3] * (r2 + 2 * ray.x() * ray.x());
    const double dy = 2 * c[3] * ray.x() * ray.y() + c[2] * (r2 + 2 * ray.y() * ray.y());
    ray = Eigen::Vector2d((observed.x() - dx) * icdist, (observed.y() - dy) * icdist);
  }
  return ray;
}

}  // namespace

Eigen::Vector2d pixel_to_ray(const CameraIntrinsics& k, const Eigen::Vector2d& pixel_px) {
  const Eigen::Vector2d ray((pixel_px.x() - k.cx_px) / k.fx_px, (pixel_px.y() - k.cy_px) / k.fy_px);
  switch (k.distortion) {
    case Distortion::none:
      return ray;
    case Distortion::brown_conrady:
      return undistort_brown_conrady(k.coeffs, ray);
    case Distortion::inverse_brown_conrady:
      return undistort_inverse_brown_conrady(k.coeffs, ray);
  }
  return ray;
}

Eigen::Vector3d deproject(const CameraIntrinsics& k, const Eigen::Vector2d& pixel_px, double depth_m) {
  const Eigen::Vector2d ray = pixel_to_ray(k, pixel_px);
  return {ray.x() * depth_m, ray.y() * depth_m, depth_m};
}

Eigen::Vector2d project(const CameraIntrinsics& k, const Eigen::Vector3d& p) {
  double x = p.x() / p.z();
  double y = p.y() / p.z();
  const auto& c = k.coeffs;
  const double r2 = x * x + y * y;
  if (k.distortion == Distortion::inverse_brown_conrady) {
    const double f = radial_factor(c, r2);
    x *= f;
    y *= f;
    const double dx = x + 2 * c[2] * x * y + c[3] * (r2 + 2 * x * x);
    const double dy = y + 2 * c[3] * x * y + c[2] * (r2 + 2 * y * y);
    x = dx;
    y = dy;
  } else if (k.distortion == Distortion::brown_conrady) {
    const double f = radial_factor(c, r2);
    const double dx = x * f + 2 * c[2] * x * y + c[3] * (r2 + 2 * x * x);
    const double dy = y * f + 2 * c[3] * x * y + c[2] * (r2 + 2 * y * y);
    x = dx;
    y = dy;
  }
  return {x * k.fx_px + k.cx_px, y * k.fy_px + k.cy_px};
}

}  // namespace swoop
