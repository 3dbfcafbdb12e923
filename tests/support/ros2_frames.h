#pragma once
// What the tests that feed vision as realsense-ros would share: the pose its stand-ins publish beside the frames,
// and the library's own target for a frame that arrived so (its intrinsics through a CameraInfo).

#include <Eigen/Core>

#include "camera/frame_source.h"
#include "ros2/realsense_receiver.h"
#include "vision/perception.h"

namespace swoop::test {

// The drone's pose on the stand-ins' /drone/pose: level, 0.85 m up.
inline DronePose stand_in_pose() { return {{0.0, 0.0, 0.85}, {}}; }

// The library's target for the frame, with the intrinsics vision reads off its CameraInfo; a failure (and NaN) when
// the library cannot plan it.
inline Eigen::Vector3d library_target(Perception& library, const SourceFrame& f) {
  const CameraIntrinsics as_read = ros2::intrinsics_of(ros2::camera_info_of(f.intrinsics, {}));
  const FramePerception want = library.run(f.color_bgr, f.depth, as_read, stand_in_pose());
  EXPECT_TRUE(want.usable()) << f.name << ": vision planned a frame the library cannot: " << want.reason;
  if (!want.usable()) return Eigen::Vector3d::Constant(std::nan(""));
  return want.plan.target_world.metres;
}

}  // namespace swoop::test
