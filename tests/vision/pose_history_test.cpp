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
  PoseHistory h(0.1);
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

// Hand-computed: 1 m and 0.1 rad of yaw per 100 ms; 50 ms after the newest pose.
TEST(PoseHistory, ExtrapolatesAtTheVelocityBetweenTheNewestTwo) {
  PoseHistory h(0.1, 5.0, PoseAtCapture::extrapolate);
  h.add({{0, 0, 1}, {0, 0, 0.0}}, 1000 * kMs);
  h.add({{1, 0, 1}, {0, 0, 0.1}}, 1100 * kMs);
  const auto p = h.at(1150 * kMs);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->position_m.x(), 1.5, 1e-12);
  EXPECT_NEAR(p->position_m.z(), 1.0, 1e-12);
  EXPECT_NEAR(p->attitude.yaw_rad, 0.15, 1e-12);
  EXPECT_NEAR(h.at(1050 * kMs)->position_m.x(), 0.5, 1e-12);  // between them: interpolated as ever
  EXPECT_FALSE(h.at(1250 * kMs).has_value());                 // beyond the tolerance: no pose
  PoseHistory holding(0.1);                                   // the default holds the newest
  holding.add({{0, 0, 1}, {}}, 1000 * kMs);
  holding.add({{1, 0, 1}, {}}, 1100 * kMs);
  EXPECT_EQ(holding.at(1150 * kMs)->position_m.x(), 1.0);
}

TEST(PoseHistory, ExtrapolatesYawTheShorterWayAcrossPi) {
  PoseHistory h(0.1, 5.0, PoseAtCapture::extrapolate);
  h.add({{0, 0, 0}, {0, 0, std::numbers::pi - 0.1}}, 0);
  h.add({{0, 0, 0}, {0, 0, -std::numbers::pi + 0.1}}, 100 * kMs);  // +0.2 rad through pi
  const double yaw = h.at(150 * kMs)->attitude.yaw_rad;
  EXPECT_NEAR(std::remainder(yaw - (-std::numbers::pi + 0.2), 2 * std::numbers::pi), 0.0, 1e-12);
}

// Two poses far apart in time (the bridge was away) give no velocity to trust: the newest is held.
TEST(PoseHistory, NoExtrapolationFromAnOldVelocity) {
  PoseHistory h(0.1, 5.0, PoseAtCapture::extrapolate);
  h.add({{0, 0, 0}, {}}, 0);
  h.add({{1, 0, 0}, {}}, 2000 * kMs);
  EXPECT_EQ(h.at(2050 * kMs)->position_m.x(), 1.0);
  PoseHistory single(0.1, 5.0, PoseAtCapture::extrapolate);
  single.add({{3, 0, 0}, {}}, 0);
  EXPECT_EQ(single.at(50 * kMs)->position_m.x(), 3.0);
}

// This machine's clock steps back an hour (NTP correcting it): the old history is dropped and the poses on
// the new clock serve at once, instead of every pose being skipped for an hour.
TEST(PoseHistory, AClockStepBackStartsTheHistoryAfresh) {
  PoseHistory h(0.1);
  const std::int64_t hour = 3'600'000 * kMs;
  h.add({{9, 9, 9}, {}}, hour + 1000 * kMs);
  h.add({{9, 9, 9}, {}}, hour + 1100 * kMs);
  h.add({{0, 0, 1}, {}}, 1000 * kMs);
  h.add({{1, 0, 1}, {}}, 1100 * kMs);
  const auto p = h.at(1050 * kMs);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->position_m.x(), 0.5, 1e-12);
  EXPECT_FALSE(h.at(hour + 1050 * kMs).has_value());
}

TEST(PoseHistory, KeepsOnlyTheRecentPast) {
  PoseHistory h(0.1, 1.0);
  for (int i = 0; i <= 30; ++i) h.add({{double(i), 0, 0}, {}}, i * 100 * kMs);
  EXPECT_LE(h.size(), 11u);
  h.add({{-1, 0, 0}, {}}, 2950 * kMs);  // out of order, within the history: ignored
  EXPECT_EQ(h.at(3000 * kMs)->position_m.x(), 30.0);
}

}  // namespace
}  // namespace swoop
