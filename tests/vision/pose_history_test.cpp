#include "vision/pose_history.h"

#include <gtest/gtest.h>

#include <numbers>

namespace swoop {
namespace {

constexpr std::int64_t kMs = 1'000'000;

TEST(PoseHistory, InterpolatesBetweenTheBracketingPoses) {
  PoseHistory h(0.1);
  h.add({{0, 0, 1}, {0.0, 0.0, 0.0}}, 1000 * kMs);
  h.add({{1, 2, 1}, {0.2, 0.0, 1.0}}, 1100 * kMs);
  const auto p = h.at(1025 * kMs);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->position_m.x(), 0.25, 1e-12);
  EXPECT_NEAR(p->position_m.y(), 0.5, 1e-12);
  EXPECT_NEAR(p->attitude.roll_rad, 0.05, 1e-12);
  EXPECT_NEAR(p->attitude.yaw_rad, 0.25, 1e-12);
}

TEST(PoseHistory, YawInterpolatesTheShorterWayAcrossPi) {
  PoseHistory h;
  h.add({{0, 0, 0}, {0, 0, std::numbers::pi - 0.1}}, 0);
  h.add({{0, 0, 0}, {0, 0, -std::numbers::pi + 0.1}}, 100 * kMs);
  const double yaw = h.at(50 * kMs)->attitude.yaw_rad;
  EXPECT_NEAR(std::remainder(yaw - std::numbers::pi, 2 * std::numbers::pi), 0.0, 1e-12);  // through pi, not 0
}

TEST(PoseHistory, OutsideTheSamplesOnlyWithinTheTolerance) {
  PoseHistory h(0.1);
  EXPECT_FALSE(h.at(0).has_value());
  h.add({{1, 0, 0}, {}}, 1000 * kMs);
  h.add({{2, 0, 0}, {}}, 1200 * kMs);
  EXPECT_EQ(h.at(950 * kMs)->position_m.x(), 1.0);
  EXPECT_EQ(h.at(1250 * kMs)->position_m.x(), 2.0);
  EXPECT_FALSE(h.at(850 * kMs).has_value());   // before the drone said where it was
  EXPECT_FALSE(h.at(1350 * kMs).has_value());  // the bridge has gone quiet: stale
}

TEST(PoseHistory, KeepsOnlyTheRecentPast) {
  PoseHistory h(0.1, 1.0);
  for (int i = 0; i <= 30; ++i) h.add({{double(i), 0, 0}, {}}, i * 100 * kMs);
  EXPECT_LE(h.size(), 11u);
  h.add({{-1, 0, 0}, {}}, 5 * kMs);  // out of order: ignored
  EXPECT_EQ(h.at(3000 * kMs)->position_m.x(), 30.0);
}

}  // namespace
}  // namespace swoop
