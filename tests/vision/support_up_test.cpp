// Which way is up: a camera that is not where the drone pose says (an arm or a top-down camera over a table)
// sees the bottle's axis tilted from the pose's vertical; the support plane's normal puts it right.

#include <gtest/gtest.h>

#include "geometry/mounting.h"
#include "sim/renderer.h"
#include "sim/scene.h"
#include "sim/sensor_model.h"
#include "vision/perception.h"

namespace swoop {
namespace {

struct TiltedView {
  Scene scene;
  SensedFrame sensed;
  Eigen::Vector3d centre_camera_m;  // the truth, in the camera frame
  Eigen::Vector3d up_camera;        // the world's vertical, in the camera frame
  // Off the truth across the vertical: the centre estimates place the axis; their height follows what is seen.
  double horizontal_error_m(const Position<CameraFrame>& estimate) const {
    const Eigen::Vector3d d = estimate.metres - centre_camera_m;
    return (d - d.dot(up_camera) * up_camera).norm();
  }
};

// The camera pitched down `pitch_deg` instead of the mounting's 30, the drone `ahead_m` from a bottle, 0.95 m up.
TiltedView tilted_view(double pitch_deg = 60.0, double ahead_m = 0.55) {
  TiltedView v;
  v.scene.objects.push_back(make_bottle({0, 0}, 0.0));
  DronePose pose;
  pose.position_m = {-ahead_m, 0.0, 0.95};
  CameraMounting steep;
  steep.rotation.pitch_rad = degrees_to_radians(-pitch_deg);
  const T_world_camera camera = world_from_camera(pose, steep, PoseConvention{});
  const CameraIntrinsics k = d455_color_640x480();
  const RenderedFrame frame = render(v.scene, k, camera);
  v.sensed = sense(frame.color_bgr, frame.depth_m, k, DepthSensorModel{}, 1);
  v.centre_camera_m = (camera.inverse() * v.scene.objects[0].centre_world).metres;
  v.up_camera = camera.inverse().rotate(Eigen::Vector3d::UnitZ());
  return v;
}

FramePerception perceive(const TiltedView& v, double max_up_disagreement_deg, double ahead_m = 0.55) {
  PerceptionConfig c;
  c.planner.grasp.max_up_disagreement_deg = max_up_disagreement_deg;
  DronePose told;  // the pose the planner is given: level, with the 30-degree mounting
  told.position_m = {-ahead_m, 0.0, 0.95};
  return Perception(c).run(v.sensed.color_bgr, v.sensed.depth, d455_color_640x480(), told);
}

TEST(SupportUp, ThePlanesNormalReplacesAPoseThatDisagrees) {
  const TiltedView v = tilted_view();
  const FramePerception by_plane = perceive(v, 5.0);
  ASSERT_TRUE(by_plane.usable()) << by_plane.reason;
  EXPECT_EQ(by_plane.plan.up_source, UpSource::support_plane);
  EXPECT_NEAR(by_plane.plan.up_disagreement_deg, 30.0, 2.0);
  const double plane_error_m = v.horizontal_error_m(by_plane.plan.target_camera);
  EXPECT_LT(plane_error_m, 0.01);

  const FramePerception by_pose = perceive(v, 180.0);  // the pose's up, whatever the plane says
  ASSERT_TRUE(by_pose.usable()) << by_pose.reason;
  EXPECT_EQ(by_pose.plan.up_source, UpSource::pose);
  EXPECT_GT(v.horizontal_error_m(by_pose.plan.target_camera), 2 * plane_error_m);
}

// A nearly top-down camera (pitched 75 degrees, 0.25 m behind the bottle, 0.95 m up) where the pose says 30:
// horizontal error 2.0 mm with the plane's up, 5.3 mm with the pose's.
TEST(SupportUp, ANearlyTopDownCameraTakesUpFromThePlane) {
  const TiltedView v = tilted_view(75.0, 0.25);
  const FramePerception by_plane = perceive(v, 5.0, 0.25);
  ASSERT_TRUE(by_plane.usable()) << by_plane.reason;
  EXPECT_EQ(by_plane.plan.up_source, UpSource::support_plane);
  EXPECT_NEAR(by_plane.plan.up_disagreement_deg, 45.0, 2.0);
  const double plane_error_m = v.horizontal_error_m(by_plane.plan.target_camera);
  const FramePerception by_pose = perceive(v, 180.0, 0.25);
  ASSERT_TRUE(by_pose.usable()) << by_pose.reason;
  EXPECT_LT(plane_error_m, 0.01);
  EXPECT_GT(v.horizontal_error_m(by_pose.plan.target_camera), 2 * plane_error_m);
}

TEST(SupportUp, APoseThatAgreesIsKept) {
  Scene scene;
  scene.objects.push_back(make_bottle({0, 0}, 0.0));
  DronePose pose;
  pose.position_m = {-0.9, 0.0, 0.85};
  const CameraIntrinsics k = d455_color_640x480();
  const RenderedFrame frame = render(scene, k, world_from_camera(pose, CameraMounting{}, PoseConvention{}));
  const SensedFrame sensed = sense(frame.color_bgr, frame.depth_m, k, DepthSensorModel{}, 1);
  const FramePerception p = Perception(PerceptionConfig{}).run(sensed.color_bgr, sensed.depth, k, pose);
  ASSERT_TRUE(p.usable()) << p.reason;
  EXPECT_EQ(p.plan.up_source, UpSource::pose);
  EXPECT_LT(p.plan.up_disagreement_deg, 2.0);
  EXPECT_LT((p.plan.target_world.metres - scene.objects[0].centre_world.metres).head<2>().norm(), 0.01);
}

}  // namespace
}  // namespace swoop
