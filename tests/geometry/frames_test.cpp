#include "geometry/frames.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/euler.h"
#include "geometry/mounting.h"

namespace swoop {
namespace {

constexpr double kTol = 1e-12;
const double kCos30 = std::sqrt(3.0) / 2.0;

void expect_near(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tol = 1e-12) {
  EXPECT_NEAR(actual.x(), expected.x(), tol);
  EXPECT_NEAR(actual.y(), expected.y(), tol);
  EXPECT_NEAR(actual.z(), expected.z(), tol);
}

TEST(Euler, ActiveYawTurnsXTowardsY) {
  const Eigen::Matrix3d r = rotation_matrix({0, 0, degrees_to_radians(90)}, RotationConvention::active);
  expect_near(r * Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
}

TEST(Euler, OriginalPassiveYawTurnsXAwayFromY) {
  // The original's rz = [[c, s, 0], [-s, c, 0], [0, 0, 1]].
  const Eigen::Matrix3d r = rotation_matrix({0, 0, degrees_to_radians(90)}, RotationConvention::original_passive);
  expect_near(r * Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY());
}

TEST(Euler, ComposesZThenYThenX) {
  // Active, roll 90 then yaw 90 (R = Rz * Rx): y -> z (roll) -> z (yaw leaves z), x -> x -> y.
  const Eigen::Matrix3d r =
      rotation_matrix({degrees_to_radians(90), 0, degrees_to_radians(90)}, RotationConvention::active);
  expect_near(r * Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
  expect_near(r * Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
  // The passive matrices compose to the transpose of the active X-Y-Z product.
  const EulerXYZ a{0.3, -0.4, 1.1};
  const Eigen::Matrix3d rx = rotation_matrix({a.roll_rad, 0, 0}, RotationConvention::active);
  const Eigen::Matrix3d ry = rotation_matrix({0, a.pitch_rad, 0}, RotationConvention::active);
  const Eigen::Matrix3d rz = rotation_matrix({0, 0, a.yaw_rad}, RotationConvention::active);
  EXPECT_TRUE(rotation_matrix(a, RotationConvention::original_passive).isApprox((rx * ry * rz).transpose(), kTol));
}

TEST(Euler, AnglesOfAHandComputedRotation) {
  // x -> y, y -> -x: a quarter turn about z, which the original's matrices call yaw -90 degrees.
  Eigen::Matrix3d quarter;
  quarter << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  const EulerXYZ active = euler_of(quarter, RotationConvention::active);
  EXPECT_NEAR(active.yaw_rad, M_PI / 2, kTol);
  EXPECT_NEAR(active.roll_rad, 0.0, kTol);
  EXPECT_NEAR(active.pitch_rad, 0.0, kTol);
  EXPECT_NEAR(euler_of(quarter, RotationConvention::original_passive).yaw_rad, -M_PI / 2, kTol);
  // Roll 90 then yaw 90 (ComposesZThenYThenX): y -> z, x -> y.
  Eigen::Matrix3d roll_then_yaw;
  roll_then_yaw << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  const EulerXYZ a = euler_of(roll_then_yaw, RotationConvention::active);
  EXPECT_NEAR(a.roll_rad, M_PI / 2, kTol);
  EXPECT_NEAR(a.yaw_rad, M_PI / 2, kTol);
}

TEST(Euler, AnglesRoundTripInBothConventionsAndAtGimbalLock) {
  for (RotationConvention c : {RotationConvention::active, RotationConvention::original_passive}) {
    for (const EulerXYZ& angles : {EulerXYZ{0.3, -0.4, 1.1}, EulerXYZ{-2.5, 1.2, -3.0}, EulerXYZ{0.2, M_PI / 2, 0.7}}) {
      const Eigen::Matrix3d r = rotation_matrix(angles, c);
      EXPECT_TRUE(rotation_matrix(euler_of(r, c), c).isApprox(r, 1e-9)) << kRotationConventionNames.name(c);
    }
  }
}

TEST(Mounting, APoseGivenAsARotationComesBackAsThatRotation) {
  // The original's convention: pitch negated, passive matrices; and ROS's: active, as given.
  const Eigen::Matrix3d r = rotation_matrix({0.1, -0.2, 0.9}, RotationConvention::active);
  for (const PoseConvention& c : {PoseConvention{}, PoseConvention{false, RotationConvention::active}}) {
    const DronePose pose = drone_pose_of({1, 2, 3}, r, c);
    const T_world_body world_body = world_from_body(pose, c);
    EXPECT_TRUE(world_body.linear().isApprox(r, 1e-12));
    expect_near(world_body.translation_m(), {1, 2, 3});
  }
  const DronePose ros = drone_pose_of({0, 0, 0}, r, {false, RotationConvention::active});
  EXPECT_NEAR(ros.attitude.yaw_rad, 0.9, kTol);
  EXPECT_NEAR(ros.attitude.pitch_rad, -0.2, kTol);
}

TEST(Mounting, OriginalAxisMapSendsCameraAxesToBodyAxes) {
  const Eigen::Matrix3d a = CameraMounting::original_axis_map();
  expect_near(a * Eigen::Vector3d(0, 0, 1), {1, 0, 0});   // forward
  expect_near(a * Eigen::Vector3d(1, 0, 0), {0, 1, 0});   // right
  expect_near(a * Eigen::Vector3d(0, 1, 0), {0, 0, -1});  // image down is body down (z up)
  EXPECT_NEAR(a.determinant(), -1.0, kTol);               // a reflection, as in the original
}

TEST(Mounting, OriginalBodyFromCameraMatchesHandComputedPoints) {
  const T_body_camera T = body_from_camera(CameraMounting{});
  // Forward 1 m: (1, 0, 0) pitched 30 deg down -> (cos 30, 0, -sin 30), plus (0.1267, -0.01, -0.09).
  expect_near((T * Position<CameraFrame>{{0, 0, 1}}).metres, {kCos30 + 0.1267, -0.01, -0.5 - 0.09});
  // Right 1 m is untouched by a pitch.
  expect_near((T * Position<CameraFrame>{{1, 0, 0}}).metres, {0.1267, 0.99, -0.09});
  // Image-down 1 m: (0, 0, -1) pitched -> (-sin 30, 0, -cos 30).
  expect_near((T * Position<CameraFrame>{{0, 1, 0}}).metres, {-0.5 + 0.1267, -0.01, -kCos30 - 0.09});
}

TEST(Mounting, WorldFromBodyUsesTheNegatedPitchAndTheDronePosition) {
  DronePose pose;
  pose.position_m = {1, 2, 3};
  pose.attitude.pitch_rad = degrees_to_radians(30);  // applied as -30 deg, like the mounting's
  const T_world_body T = world_from_body(pose, PoseConvention{});
  expect_near((T * Position<BodyFrame>{{1, 0, 0}}).metres, {1 + kCos30, 2, 3 - 0.5});
  PoseConvention no_negation;
  no_negation.negate_pitch = false;
  expect_near((world_from_body(pose, no_negation) * Position<BodyFrame>{{1, 0, 0}}).metres, {1 + kCos30, 2, 3 + 0.5});
}

TEST(Mounting, WorldFromBodyYawMatchesTheOriginal) {
  DronePose pose;
  pose.position_m = {1, 2, 3};
  pose.attitude.yaw_rad = degrees_to_radians(90);
  expect_near((world_from_body(pose, PoseConvention{}) * Position<BodyFrame>{{1, 0, 0}}).metres, {1, 1, 3});
}

TEST(Transform, CameraToWorldChainMatchesHandComputedPoint) {
  DronePose pose;
  pose.position_m = {1, 2, 3};
  const T_world_camera T = world_from_camera(pose, CameraMounting{}, PoseConvention{});
  expect_near((T * Position<CameraFrame>{{0, 0, 1}}).metres, {1 + kCos30 + 0.1267, 1.99, 3 - 0.59});
}

TEST(Transform, InverseUndoesTheTransform) {
  DronePose pose;
  pose.position_m = {0.4, -1.2, 0.9};
  pose.attitude = {0.1, -0.2, 2.5};
  const T_world_camera T = world_from_camera(pose, CameraMounting{}, PoseConvention{});
  const Position<CameraFrame> p{{0.3, -0.1, 1.4}};
  expect_near((T.inverse() * (T * p)).metres, p.metres, 1e-12);
  EXPECT_TRUE(T.is_orthogonal());
  EXPECT_FALSE(T.is_proper_rotation());  // the original's frames are left-handed
}

TEST(Mounting, ActiveRightHandedMountingIsAProperRotation) {
  CameraMounting frd;
  frd.axis_map << 0, 0, 1, 1, 0, 0, 0, 1, 0;  // body = (z, x, y): forward, right, down
  frd.convention = RotationConvention::active;
  const T_body_camera T = body_from_camera(frd);
  EXPECT_TRUE(T.is_proper_rotation());
  // Forward pitched 30 deg down in a z-down body frame: +z.
  expect_near(T.rotate({0, 0, 1}), {kCos30, 0, 0.5});
}

TEST(Mounting, NonOrthogonalAxisMapIsRejected) {
  CameraMounting bad;
  bad.axis_map = Eigen::Matrix3d::Constant(1.0);
  EXPECT_THROW(body_from_camera(bad), std::invalid_argument);
}

}  // namespace
}  // namespace swoop
