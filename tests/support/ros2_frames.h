#pragma once
// What the tests that feed vision as realsense-ros would share: the colour CameraInfo of a frame (as realsense-ros
// fills it), the pose its stand-ins publish beside, and the library's own target for a frame that arrived so.

#include <Eigen/Core>

#include "camera/frame_source.h"
#include "ros2/realsense_receiver.h"
#include "vision/perception.h"

namespace swoop::test {

inline ros2::CameraInfo camera_info_of(const CameraIntrinsics& k, const ros2::Header& header) {
  ros2::CameraInfo info;
  info.header = header;
  info.width = static_cast<std::uint32_t>(k.width_px);
  info.height = static_cast<std::uint32_t>(k.height_px);
  info.distortion_model = "plumb_bob";  // as realsense-ros says it for a D4xx colour stream
  info.d.assign(k.coeffs.begin(), k.coeffs.end());
  info.k = {k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1};
  info.r = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.p = {k.fx_px, 0, k.cx_px, 0, 0, k.fy_px, k.cy_px, 0, 0, 0, 1, 0};
  return info;
}

// The drone's pose on the stand-ins' /drone/pose: level, 0.85 m up.
inline DronePose stand_in_pose() { return {{0.0, 0.0, 0.85}, {}}; }

// The library's target for the frame, with the intrinsics vision reads off its CameraInfo; a failure (and NaN) when
// the library cannot plan it.
inline Eigen::Vector3d library_target(Perception& library, const SourceFrame& f) {
  const CameraIntrinsics as_read = ros2::intrinsics_of(camera_info_of(f.intrinsics, {}));
  const FramePerception want = library.run(f.color_bgr, f.depth, as_read, stand_in_pose());
  EXPECT_TRUE(want.usable()) << f.name << ": vision planned a frame the library cannot: " << want.reason;
  if (!want.usable()) return Eigen::Vector3d::Constant(std::nan(""));
  return want.plan.target_world.metres;
}

}  // namespace swoop::test
