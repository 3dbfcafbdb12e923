#include "ros2/pose_topic.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rosmsg/ros_messages.h"
#include "support/test_data.h"

namespace swoop::ros2 {
namespace {

// A pose stamped 30 ms before its receipt, yawed 90 degrees about z (quaternion (cos 45, 0, 0, sin 45)): ROS's
// convention (active, pitch as given) reads yaw pi/2 at (1, 2, 3), placed on the steady clock 30 ms before the
// receipt's steady instant.
TEST(PoseTopic, AStampedPoseBecomesTheDronePoseAtItsInstantOnTheSteadyClock) {
  PoseStamped p;
  const Instant received{1'700'000'000'030'000'000, 5'000'000'000};
  p.header = {1'700'000'000'000'000'000, "world"};
  p.pose.position_m = {1, 2, 3};
  p.pose.orientation = Eigen::Quaterniond(std::cos(M_PI / 4), 0, 0, std::sin(M_PI / 4));
  const auto [pose, steady] = pose_of(encode(p), received, PoseConvention{false, RotationConvention::active});
  EXPECT_NEAR(pose.attitude.yaw_rad, M_PI / 2, 1e-9);
  EXPECT_NEAR(pose.attitude.roll_rad, 0.0, 1e-9);
  EXPECT_NEAR(pose.position_m.y(), 2.0, 1e-12);
  EXPECT_EQ(steady, 5'000'000'000 - 30'000'000);
  const std::vector<std::uint8_t> junk = {1, 2, 3};
  test::error_code_of([&] { pose_of(junk, received, PoseConvention{}); });  // a named error, not a crash
}

}  // namespace
}  // namespace swoop::ros2
