#include "vision/target_smoother.h"

#include <gtest/gtest.h>

namespace swoop {
namespace {

constexpr std::int64_t kSecond = 1'000'000'000;

TimedTarget at(double x, double y, double z, std::int64_t t_ns) { return {Position<WorldFrame>{{x, y, z}}, t_ns}; }

SmoothingConfig mode(SmoothingMode m) {
  SmoothingConfig c;
  c.mode = m;
  return c;
}

TEST(TargetSmoother, MeanOfLastTenAsTheOriginal) {
  TargetSmoother s(mode(SmoothingMode::mean_of_last));
  for (int i = 1; i <= 12; ++i) s.add(at(i, 0, 0, i));
  // 3 + 4 + ... + 12 = 75 over 10.
  EXPECT_DOUBLE_EQ(s.current(12)->metres.x(), 7.5);
}

// This machine's clock steps back an hour: the estimates stamped on the old clock lie an hour "ahead" and are
// as stale as old ones; the answer rests on the new clock's estimates alone.
TEST(TargetSmoother, EstimatesFromBeforeAClockStepBackAreForgotten) {
  TargetSmoother s(mode(SmoothingMode::mean_of_last));
  const std::int64_t hour = 3600 * kSecond;
  for (int i = 0; i < 5; ++i) s.add(at(9, 9, 9, hour + i));
  EXPECT_FALSE(s.current(10 * kSecond).has_value());
  s.add(at(1, 0, 0, 10 * kSecond));
  EXPECT_DOUBLE_EQ(s.current(10 * kSecond)->metres.x(), 1.0);
}

TEST(TargetSmoother, NoneAnswersTheLatest) {
  TargetSmoother s(mode(SmoothingMode::none));
  s.add(at(1, 2, 3, 0));
  s.add(at(4, 5, 6, 1));
  EXPECT_EQ(s.current(1)->metres, Eigen::Vector3d(4, 5, 6));
}

TEST(TargetSmoother, RobustIgnoresOneBadMaskWhereTheMeanIsDragged) {
  TargetSmoother robust(mode(SmoothingMode::robust));
  TargetSmoother mean(mode(SmoothingMode::mean_of_last));
  for (int i = 0; i < 9; ++i) {
    robust.add(at(1.0 + 0.001 * (i % 3), 0, 0.2, i));
    mean.add(at(1.0 + 0.001 * (i % 3), 0, 0.2, i));
  }
  EXPECT_FALSE(robust.add(at(1.6, 0, 0.2, 9)));  // a mask that leaked onto the wall behind
  mean.add(at(1.6, 0, 0.2, 9));
  EXPECT_NEAR(robust.current(9)->metres.x(), 1.001, 1e-9);
  EXPECT_NEAR(mean.current(9)->metres.x(), 1.061, 1e-3);  // 6 cm off for the next 10 frames
}

TEST(TargetSmoother, RobustRelocksWhenSeveralOutliersAgree) {
  SmoothingConfig c = mode(SmoothingMode::robust);
  c.relock_after = 3;
  TargetSmoother s(c);
  for (int i = 0; i < 5; ++i) s.add(at(1.0, 0, 0, i));
  EXPECT_FALSE(s.add(at(2.0, 0, 0, 5)));
  EXPECT_FALSE(s.add(at(2.01, 0, 0, 6)));
  EXPECT_TRUE(s.add(at(1.99, 0, 0, 7)));  // three agree: the object moved
  EXPECT_NEAR(s.current(7)->metres.x(), 2.0, 1e-9);
  EXPECT_EQ(s.size(), 3u);
}

TEST(TargetSmoother, DisagreeingOutliersDoNotRelock) {
  TargetSmoother s(mode(SmoothingMode::robust));
  for (int i = 0; i < 5; ++i) s.add(at(1.0, 0, 0, i));
  EXPECT_FALSE(s.add(at(2.0, 0, 0, 5)));
  EXPECT_FALSE(s.add(at(0.0, 1, 0, 6)));
  EXPECT_FALSE(s.add(at(3.0, 0, 1, 7)));
  EXPECT_NEAR(s.current(7)->metres.x(), 1.0, 1e-9);
}

TEST(TargetSmoother, EstimatesOlderThanTheMaximumAgeAreForgottenInEveryMode) {
  for (SmoothingMode m : {SmoothingMode::none, SmoothingMode::mean_of_last, SmoothingMode::robust}) {
    SmoothingConfig c = mode(m);
    c.max_age_s = 2.0;
    TargetSmoother s(c);
    s.add(at(1, 0, 0, 0));
    s.add(at(1.01, 0, 0, kSecond));
    EXPECT_TRUE(s.current(2 * kSecond).has_value());
    EXPECT_FALSE(s.current(4 * kSecond).has_value()) << kSmoothingNames.name(m);
  }
}

TEST(TargetSmoother, InvalidConfigurationsAreRefused) {
  SmoothingConfig c;
  c.window = 0;
  EXPECT_THROW(TargetSmoother{c}, std::invalid_argument);
  c = {};
  c.gate_m = -1;
  EXPECT_THROW(TargetSmoother{c}, std::invalid_argument);
}

}  // namespace
}  // namespace swoop
