#pragma once
// Pinhole camera with the distortion models of librealsense, and the
// deprojection / projection functions as librealsense's rsutil.h defines them.

#include <Eigen/Core>
#include <array>
#include <string>

#include "core/enum_names.h"

namespace swoop {

enum class Distortion {
  none,
  brown_conrady,          // coefficients map undistorted -> distorted (projection is closed form)
  inverse_brown_conrady,  // RealSense color stream; deprojection is closed form in old SDKs, iterative now
};
inline constexpr EnumNames<Distortion, 3> kDistortionNames{
    {{{Distortion::none, "none"},
      {Distortion::brown_conrady, "brown_conrady"},
      {Distortion::inverse_brown_conrady, "inverse_brown_conrady"}}},
    "distortion model"};

struct CameraIntrinsics {
  int width_px = 0;
  int height_px = 0;
  double fx_px = 0.0;
  double fy_px = 0.0;
  double cx_px = 0.0;
  double cy_px = 0.0;
  double depth_scale_m_per_unit = 0.001;
  Distortion distortion = Distortion::none;
  std::array<double, 5> coeffs{};  // k1, k2, p1, p2, k3 (librealsense order)

  bool contains(double u_px, double v_px) const {
    return u_px >= 0.0 && v_px >= 0.0 && u_px < width_px && v_px < height_px;
  }
  bool operator==(const CameraIntrinsics&) const = default;
};

// Checks positive sizes and focal lengths and finite values; throws std::invalid_argument naming the field.
void validate(const CameraIntrinsics& intrinsics);

// The RealSense D455 colour-aligned intrinsics of the original system at 640x480.
CameraIntrinsics d455_color_640x480();

// Normalised ray (x/z, y/z) of a pixel, undoing the distortion model.
Eigen::Vector2d pixel_to_ray(const CameraIntrinsics& intrinsics, const Eigen::Vector2d& pixel_px);

// Point in the camera frame (x right, y down, z forward; metres) seen at a pixel with depth z.
Eigen::Vector3d deproject(const CameraIntrinsics& intrinsics, const Eigen::Vector2d& pixel_px, double depth_m);

// Pixel at which a point in the camera frame (z > 0) is seen.
Eigen::Vector2d project(const CameraIntrinsics& intrinsics, const Eigen::Vector3d& point_camera_m);

}  // namespace swoop
