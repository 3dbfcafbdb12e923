// What the viewers get to place things: /tf from the pose and the mounting, checked against hand-computed cases.

#include "vision/view_messages.h"

#include <gtest/gtest.h>

#include "vision/vision_config.h"

namespace swoop {
namespace {

const NamedTransform* find(const std::vector<NamedTransform>& all, const std::string& child) {
  for (const auto& t : all) {
    if (t.child_frame == child) return &t;
  }
  return nullptr;
}

// The original mounting is a reflection (geometry/mounting.h): world -> body only, no rotation can say body ->
// camera.
TEST(WorldTransforms, TheOriginalMountingGivesNoCameraFrame) {
  const ViewSettings original;
  const auto tf = world_transforms({{1.0, 2.0, 3.0}, {}}, original);
  ASSERT_NE(find(tf, "body"), nullptr);
  EXPECT_EQ(find(tf, "camera"), nullptr);
  EXPECT_FALSE(body_camera_transform(original)) << "nothing for ROS 2's /tf_static either";
}

// config/ros_flu.json: FLU body, active rotations, camera 30 degrees down. A drone at (1, 2, 3) turned 90 degrees
// left: the optical axis, forward and 30 degrees down in the body, points along world y and down; the image's x,
// the body's right, along world +x.
TEST(WorldTransforms, TheRosFluConfigurationPlacesTheCameraHandComputed) {
  const SwoopConfig ros = load_swoop_config(std::string(SWOOP_SOURCE_DIR) + "/config/ros_flu.json");
  const ViewSettings view{ros.planner.mounting, ros.planner.pose_convention};
  DronePose pose{{1.0, 2.0, 3.0}, {}};
  pose.attitude.yaw_rad = degrees_to_radians(90.0);
  const auto tf = world_transforms(pose, view);
  const NamedTransform* body = find(tf, "body");
  const NamedTransform* camera = find(tf, "camera");
  ASSERT_NE(body, nullptr);
  ASSERT_NE(camera, nullptr) << "FLU is right-handed: body -> camera is a rotation";
  ASSERT_TRUE(body_camera_transform(view)) << "ROS 2's /tf_static carries the same";
  EXPECT_TRUE(body_camera_transform(view)->rotation.isApprox(camera->rotation, 1e-15));
  EXPECT_EQ(camera->parent_frame, "body");
  EXPECT_TRUE(camera->translation_m.isApprox(Eigen::Vector3d(0.1267, 0.01, -0.09)));

  const double c = std::cos(degrees_to_radians(30.0)), s = std::sin(degrees_to_radians(30.0));
  // In the body: the optical axis forward and down, the image's x to the right (-y), its y down and back.
  EXPECT_TRUE((camera->rotation * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d(c, 0, -s), 1e-12));
  EXPECT_TRUE((camera->rotation * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d(0, -1, 0), 1e-12));
  EXPECT_TRUE((camera->rotation * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d(-s, 0, -c), 1e-12));
  // In the world, yawed 90 degrees left: body x is world y, body y is world -x.
  const Eigen::Quaterniond world_camera = body->rotation * camera->rotation;
  EXPECT_TRUE((world_camera * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d(0, c, -s), 1e-12));
  EXPECT_TRUE((world_camera * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
  const Eigen::Vector3d camera_origin = body->translation_m + body->rotation * camera->translation_m;
  EXPECT_TRUE(camera_origin.isApprox(Eigen::Vector3d(1.0 - 0.01, 2.0 + 0.1267, 3.0 - 0.09), 1e-12));
  // The same as the planner's own T_world_camera.
  const T_world_camera planner = world_from_camera(pose, view.mounting, view.pose_convention);
  EXPECT_TRUE(planner.linear().isApprox(world_camera.toRotationMatrix(), 1e-12));
  EXPECT_TRUE(planner.translation_m().isApprox(camera_origin, 1e-12));
}

}  // namespace
}  // namespace swoop
