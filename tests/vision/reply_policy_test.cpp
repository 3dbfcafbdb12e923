// The vision server's choice of answer, without sockets or threads: hand-set plans and clock readings (steady
// clock, nanoseconds), the expected reply for each.

#include "vision/reply_policy.h"

#include <gtest/gtest.h>

#include "wire/detection_message.h"

namespace swoop {
namespace {

constexpr std::int64_t kMs = 1'000'000;
const DronePose kRequestPose{{0.5, 0.0, 1.0}, {0.0, 0.0, 0.0}};

PlannedFrame plan_at(std::int64_t reference_ns, std::optional<Eigen::Vector3d> target_m, std::uint64_t sequence = 7) {
  PlannedFrame p;
  p.timeline.sequence = sequence;
  p.reference_steady_ns = reference_ns;
  p.reference_wall_ns = 1'700'000'000'000'000'000 + reference_ns;
  p.pose = {{0.1, 0.2, 0.9}, {0.0, 0.0, 0.1}};
  if (target_m) {
    p.target_world = Position<WorldFrame>{*target_m};
    p.yaw_deg = 30.0;
    p.label = "bottle";
    p.confidence = 0.9f;
  } else {
    p.reason = "no object found";
  }
  return p;
}

ReplyPolicy policy(SmoothingMode mode = SmoothingMode::none) {
  SmoothingConfig smoothing;
  smoothing.mode = mode;
  return ReplyPolicy(Freshness{0.5, 0.2}, Workspace{}, smoothing);
}

TEST(ReplyPolicy, AYoungPlanIsPlacedWithItsOwnPoseAndThenRepeated) {
  ReplyPolicy p = policy();
  const Reply target = p.answer(plan_at(1000 * kMs, Eigen::Vector3d(1, 2, 0.5)), kRequestPose, 1100 * kMs);
  EXPECT_EQ(target.kind, ReplyKind::target);
  EXPECT_EQ(target.frame_sequence, 7u);
  EXPECT_EQ(target.pose.position_m, Eigen::Vector3d(0.1, 0.2, 0.9));  // placed with the pose at capture
  ASSERT_TRUE(target.sent.has_value());
  EXPECT_EQ(target.sent->metres, Eigen::Vector3d(1, 2, 0.5));
  EXPECT_EQ(encode(target), encode_target(*target.sent, 30.0, "bottle", 0.9f));

  const Reply repeat = p.answer(std::nullopt, kRequestPose, 1400 * kMs);  // frame 400 ms old: still young
  EXPECT_EQ(repeat.kind, ReplyKind::repeat);
  EXPECT_EQ(repeat.sent->metres, Eigen::Vector3d(1, 2, 0.5));
  const Reply later = p.answer(std::nullopt, kRequestPose, 1501 * kMs);  // 501 ms: too old to repeat
  EXPECT_EQ(later.kind, ReplyKind::nothing);
  EXPECT_EQ(later.reason, "no frame younger than 500 ms");
  EXPECT_EQ(later.pose.position_m, kRequestPose.position_m);
  EXPECT_EQ(encode(later), encode_nothing());
}

TEST(ReplyPolicy, StaleOrFutureFramesAndPlansWithoutATargetAreNothingWithTheReason) {
  ReplyPolicy p = policy();
  const Reply stale = p.answer(plan_at(1000 * kMs, Eigen::Vector3d(1, 2, 0.5)), kRequestPose, 1600 * kMs);
  EXPECT_EQ(stale.kind, ReplyKind::nothing);
  EXPECT_EQ(stale.reason, "stale frame: 600 ms old");
  const Reply ahead = p.answer(plan_at(2000 * kMs, Eigen::Vector3d(1, 2, 0.5)), kRequestPose, 1700 * kMs);
  EXPECT_EQ(ahead.kind, ReplyKind::nothing);  // stamped 300 ms ahead: never young
  const Reply none = p.answer(plan_at(1000 * kMs, std::nullopt), kRequestPose, 1010 * kMs);
  EXPECT_EQ(none.kind, ReplyKind::nothing);
  EXPECT_EQ(none.reason, "no object found");
  EXPECT_EQ(none.pose.position_m, kRequestPose.position_m);
  // Nothing was placed, so nothing is repeated.
  EXPECT_EQ(p.answer(std::nullopt, kRequestPose, 1020 * kMs).kind, ReplyKind::nothing);
}

TEST(ReplyPolicy, ATargetOutsideTheWorkspaceIsRefusedAndNotRepeated) {
  ReplyPolicy p = policy();
  const Reply far = p.answer(plan_at(1000 * kMs, Eigen::Vector3d(5000, 0, 1)), kRequestPose, 1010 * kMs);
  EXPECT_EQ(far.kind, ReplyKind::nothing);
  EXPECT_NE(far.reason.find("workspace"), std::string::npos) << far.reason;
  EXPECT_EQ(p.answer(std::nullopt, kRequestPose, 1020 * kMs).kind, ReplyKind::nothing);
}

TEST(ReplyPolicy, TheSentTargetIsTheSmoothedOneAndTheRawOneIsKept) {
  ReplyPolicy p = policy(SmoothingMode::mean_of_last);
  p.answer(plan_at(1000 * kMs, Eigen::Vector3d(1.0, 0, 0.5), 1), kRequestPose, 1010 * kMs);
  const Reply second = p.answer(plan_at(1066 * kMs, Eigen::Vector3d(1.2, 0, 0.5), 2), kRequestPose, 1080 * kMs);
  EXPECT_EQ(second.kind, ReplyKind::target);
  EXPECT_EQ(second.raw->metres, Eigen::Vector3d(1.2, 0, 0.5));
  EXPECT_NEAR(second.sent->metres.x(), 1.1, 1e-12);  // the mean of the two
}

TEST(Freshness, AgesOnTheSteadyClock) {
  const Freshness f{0.5, 0.2};
  EXPECT_DOUBLE_EQ(f.age_s(1000 * kMs, 1250 * kMs), 0.25);
  EXPECT_FALSE(f.too_old(1000 * kMs, 1500 * kMs));
  EXPECT_TRUE(f.too_old(1000 * kMs, 1501 * kMs));
  EXPECT_FALSE(f.stamped_ahead(1200 * kMs, 1000 * kMs));  // 200 ms ahead: a camera clock may lead that much
  EXPECT_TRUE(f.stamped_ahead(1201 * kMs, 1000 * kMs));
  EXPECT_TRUE(f.too_old(1201 * kMs, 1000 * kMs));
}

}  // namespace
}  // namespace swoop
