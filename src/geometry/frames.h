#pragma once
// Frame tags and frame-checked positions and transforms. A Transform<To, From>
// maps coordinates in From to coordinates in To, so T_world_body * T_body_camera
// is a T_world_camera and T_body_camera * p_world does not compile.

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>

namespace swoop {

struct CameraFrame {};  // librealsense optical frame: x right, y down, z forward
struct BodyFrame {};    // the drone body frame of the configured mounting convention
struct WorldFrame {};   // the motion-capture frame the bridge reports the drone pose in

// Their names in messages for other tools (MCAP, the live view, ROS 2's tf).
inline constexpr const char* kCameraFrameId = "camera";
inline constexpr const char* kBodyFrameId = "body";
inline constexpr const char* kWorldFrameId = "world";

template <class Frame>
struct Position {
  Eigen::Vector3d metres = Eigen::Vector3d::Zero();
};

template <class To, class From>
class Transform {
 public:
  Transform() = default;
  // `linear` must be orthogonal; it may be a reflection, as in the original mounting (see mounting.h).
  Transform(const Eigen::Matrix3d& linear, const Eigen::Vector3d& translation_m)
      : linear_(linear), translation_m_(translation_m) {}

  const Eigen::Matrix3d& linear() const { return linear_; }
  const Eigen::Vector3d& translation_m() const { return translation_m_; }

  Position<To> operator*(const Position<From>& p) const { return {linear_ * p.metres + translation_m_}; }
  Eigen::Vector3d rotate(const Eigen::Vector3d& direction_from) const { return linear_ * direction_from; }

  template <class Inner>
  Transform<To, Inner> operator*(const Transform<From, Inner>& inner) const {
    return {linear_ * inner.linear(), linear_ * inner.translation_m() + translation_m_};
  }

  Transform<From, To> inverse() const {
    const Eigen::Matrix3d inv = linear_.transpose();
    return {inv, -(inv * translation_m_)};
  }

  bool is_orthogonal(double tolerance = 1e-9) const {
    return (linear_ * linear_.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < tolerance;
  }
  bool is_proper_rotation() const { return is_orthogonal() && linear_.determinant() > 0.0; }

 private:
  Eigen::Matrix3d linear_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation_m_ = Eigen::Vector3d::Zero();
};

using T_body_camera = Transform<BodyFrame, CameraFrame>;
using T_world_body = Transform<WorldFrame, BodyFrame>;
using T_world_camera = Transform<WorldFrame, CameraFrame>;

}  // namespace swoop
