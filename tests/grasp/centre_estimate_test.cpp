#include "grasp/centre_estimate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace swoop {
namespace {

// The half of a vertical cylinder (camera frame: y down, so the axis is -y) that faces a camera at the origin.
PointCloud visible_half_cylinder(const Eigen::Vector3d& axis_point, double radius_m, double noise_m = 0.0) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, noise_m);
  PointCloud cloud;
  for (int h = 0; h < 40; ++h) {
    for (int a = -40; a <= 40; ++a) {
      const double angle = a * M_PI / 2 / 40.0;  // -90 .. 90 degrees, facing the camera
      cloud.points_m.push_back(axis_point +
                               Eigen::Vector3d(radius_m * std::sin(angle), -0.005 * h,
                                               -radius_m * std::cos(angle) + (noise_m > 0 ? noise(rng) : 0)));
    }
  }
  return cloud;
}

TEST(RoundSection, FindsTheAxisOfAHalfSeenCylinder) {
  const Eigen::Vector3d axis_point(0.05, 0.1, 1.2);
  const PointCloud cloud = visible_half_cylinder(axis_point, 0.04);
  const auto fit = fit_round_section(cloud, -Eigen::Vector3d::UnitY());
  ASSERT_TRUE(fit.has_value());
  const Eigen::Vector3d c = centroid(cloud);
  // The visible centroid lies about pi/4 of the radius in front of the axis (points are even in angle here,
  // which gives 2/pi; either way centimetres)...
  EXPECT_GT(std::abs(c.z() - axis_point.z()), 0.02);
  // ...the round-section fit on the axis, within the angle sampling's resolution.
  EXPECT_NEAR(fit->centre_m.z(), axis_point.z(), 0.002);
  EXPECT_NEAR(fit->radius_m, 0.04, 0.002);
  // It moves the centroid along the view ray only (the ray seen from above: x / z stays).
  EXPECT_NEAR(fit->centre_m.x() / fit->centre_m.z(), c.x() / c.z(), 1e-9);
  EXPECT_NEAR(fit->centre_m.y(), c.y(), 1e-12);
}

TEST(RoundSection, RobustToStereoNoise) {
  const Eigen::Vector3d axis_point(0.0, 0.0, 1.5);
  const auto fit = fit_round_section(visible_half_cylinder(axis_point, 0.035, 0.005), -Eigen::Vector3d::UnitY());
  ASSERT_TRUE(fit.has_value());
  EXPECT_NEAR(fit->centre_m.z(), axis_point.z(), 0.006);
}

TEST(RoundSection, RefusesWhatItCannotFit) {
  PointCloud few;
  for (int i = 0; i < 5; ++i) few.points_m.emplace_back(0.01 * i, 0, 1);
  EXPECT_FALSE(fit_round_section(few, Eigen::Vector3d::UnitY()).has_value());
  PointCloud line;
  for (int i = 0; i < 50; ++i) line.points_m.emplace_back(0, 0.01 * i, 1);  // no width: a 0 mm radius
  EXPECT_FALSE(fit_round_section(line, Eigen::Vector3d::UnitY()).has_value());
}

}  // namespace
}  // namespace swoop
