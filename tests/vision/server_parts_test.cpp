// The vision server's parts without sockets: its log and counters, the shared poses, the frame intake over a
// stand-in receiver, the planner between its slots, the bridge responder with its replies captured.

#include <gtest/gtest.h>

#include <deque>
#include <sstream>
#include <thread>

#include "sim/synthetic_scene.h"
#include "support/test_data.h"
#include "vision/bridge_responder.h"
#include "vision/frame_intake.h"
#include "vision/frame_planner.h"
#include "vision/server_log.h"
#include "vision/shared_poses.h"
#include "wire/detection_message.h"

namespace swoop {
namespace {

TEST(ServerLog, AGuardedStepThatThrowsIsSaidCountedAndTheThreadGoesOn) {
  std::ostringstream out;
  ServerLog log(out);
  log.guarded("planner", [] { throw std::runtime_error("out of memory"); });
  bool ran = false;
  log.guarded("planner", [&] { ran = true; });
  EXPECT_TRUE(ran);
  EXPECT_EQ(log.counters().unexpected_errors, 1u);
  EXPECT_EQ(out.str(), "vision: planner thread: unexpected error: out of memory; going on\n");
  log.note_link_events("bridge", "tcp://b", {"reopened", "reopened"}, &VisionCounters::bridge_link_resets);
  EXPECT_EQ(log.counters().bridge_link_resets, 2u);
  EXPECT_NE(out.str().find("vision: bridge link tcp://b: reopened (2 so far)\n"), std::string::npos);
}

TEST(RepeatedLines, ALineOfOneKindIsSaidOnceThenCountedThenSaidAgainWithItsCount) {
  RepeatedLines lines(std::chrono::seconds(5));
  const auto t0 = RepeatedLines::Clock::time_point{} + std::chrono::hours(1);
  std::uint64_t unsaid = 0;
  EXPECT_TRUE(lines.should_say("no frame yet", t0, unsaid));
  EXPECT_FALSE(lines.should_say("no frame yet", t0 + std::chrono::seconds(1), unsaid));
  EXPECT_FALSE(lines.should_say("no frame yet", t0 + std::chrono::seconds(2), unsaid));
  EXPECT_TRUE(lines.should_say("no frame yet", t0 + std::chrono::seconds(6), unsaid));
  EXPECT_EQ(unsaid, 2u);
  EXPECT_TRUE(lines.should_say("absurd pose", t0 + std::chrono::seconds(7), unsaid));  // another kind: at once
  EXPECT_EQ(unsaid, 0u);
}

DronePose at_x(double x) {
  DronePose p;
  p.position_m = {x, 0.0, 1.0};
  return p;
}

TEST(SharedPoses, InterpolationWaitsForThePoseAfterTheCaptureExtrapolationDoesNot) {
  SharedPoses interpolate(0.5, PoseAtCapture::interpolate);
  interpolate.add(at_x(0.0), 1'000'000'000);
  std::thread later([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    interpolate.add(at_x(1.0), 1'100'000'000);
  });
  const auto halfway = interpolate.at(1'050'000'000);  // waits for the pose at 1.1 s
  later.join();
  ASSERT_TRUE(halfway);
  EXPECT_NEAR(halfway->position_m.x(), 0.5, 1e-9);
  SharedPoses extrapolate(0.5, PoseAtCapture::extrapolate);
  extrapolate.add(at_x(0.0), 1'000'000'000);
  extrapolate.add(at_x(1.0), 1'100'000'000);
  const auto ahead = extrapolate.at(1'150'000'000);
  ASSERT_TRUE(ahead);
  EXPECT_NEAR(ahead->position_m.x(), 1.5, 1e-9);  // on at the velocity between the newest two
}

// A receiver handing out what it was given: frames, or errors as a bad message would be.
class ScriptedReceiver : public FrameReceiver {
 public:
  std::deque<std::function<std::optional<ReceivedFrame>()>> script;
  std::vector<std::string> resets;
  std::optional<ReceivedFrame> receive(Milliseconds) override {
    if (script.empty()) return std::nullopt;
    auto next = std::move(script.front());
    script.pop_front();
    return next();
  }
  std::string endpoint() const override { return "scripted"; }
  std::vector<std::string> take_link_resets() override { return std::exchange(resets, {}); }
};

// Rendered once: slow under emulation, and a frame stamped before a render may be too old to plan when taken.
const SyntheticFrame& bottle_scene() {
  static const SyntheticFrame scene = render_bottle_scene();
  return scene;
}

// Stamped as captured now (plus `lead_ns`).
ReceivedFrame frame_captured(std::uint64_t sequence, std::int64_t lead_ns = 0) {
  const SyntheticFrame& s = bottle_scene();
  const std::int64_t capture_wall_ns = now_ns() + lead_ns;
  ReceivedFrame f;
  f.frame = {sequence, {capture_wall_ns, capture_wall_ns}, s.intrinsics, DepthCodec::rvl_zstd, s.color_bgr, s.depth};
  f.received = Instant::now();
  return f;
}

TEST(FrameIntake, FramesGoIntoTheSlotBadOnesAndFramesFromTheFutureAreRefusedAndCounted) {
  std::ostringstream out;
  ServerLog log(out);
  ScriptedReceiver receiver;
  LatestSlot<ReceivedFrame> frames;
  const ServingConfig serving;
  FrameIntake intake(
      receiver, serving, [] { return std::vector<std::string>{"a stranger's key"}; }, frames, log);
  receiver.script.push_back([] { return frame_captured(1); });
  receiver.script.push_back([] { return frame_captured(2); });
  receiver.script.push_back(
      []() -> std::optional<ReceivedFrame> { throw Error(ErrorCode::corrupt_payload, "not a frame"); });
  receiver.script.push_back([] { return frame_captured(3, 2'000'000'000); });  // 2 s ahead
  receiver.script.push_back([] { return frame_captured(4, 2'000'000'000); });
  receiver.resets = {"reopened"};
  for (int i = 0; i < 5; ++i) intake.step(Milliseconds(0));
  const VisionCounters c = log.counters();
  EXPECT_EQ(c.frames_received, 2u);
  EXPECT_EQ(c.frames_overwritten, 1u);  // the planner took none
  EXPECT_EQ(c.frames_refused, 1u);
  EXPECT_EQ(c.frames_from_future, 2u);
  EXPECT_EQ(c.frame_link_resets, 1u);
  EXPECT_EQ(c.clients_refused, 5u);  // the allow-list's refusals, each step
  ASSERT_TRUE(frames.take());
  EXPECT_FALSE(frames.take());
  const std::string said = out.str();
  EXPECT_NE(said.find("refused a frame (corrupt_payload): not a frame"), std::string::npos) << said;
  EXPECT_EQ(said.find("refused frame 4"), std::string::npos) << said;  // said for the first only
  EXPECT_NE(said.find("refused frame 3: stamped"), std::string::npos) << said;
}

// An observer keeping what it is offered.
class Keeper : public PlanObserver {
 public:
  bool wants = true;
  std::vector<PlanOutcome> outcomes;
  std::vector<Reply> replies;
  bool wants_outcomes() const override { return wants; }
  void offer(const PlanOutcome& o) override { outcomes.push_back(o); }
  void note_reply(const Reply& r) override { replies.push_back(r); }
  void finish(ServerLog&) override {}
};

struct PlannerRig {
  std::ostringstream out;
  ServerLog log{out};
  ServingConfig serving;
  const PerceptionConfig defaults;
  Perception perception{defaults};
  SharedPoses poses{0.1, PoseAtCapture::interpolate};
  LatestSlot<ReceivedFrame> frames;
  LatestSlot<PlannedFrame> plans;
  std::vector<std::unique_ptr<PlanObserver>> observers;
  Keeper* keeper;
  FramePlanner planner{perception, poses, serving, frames, plans, observers, log};
  PlannerRig() {
    observers.push_back(std::make_unique<Keeper>());
    keeper = static_cast<Keeper*>(observers.back().get());
  }
};

TEST(FramePlanner, TheNewestFrameIsPlannedWithThePoseAtItsCaptureAndOfferedToEveryObserver) {
  PlannerRig rig;
  const SyntheticFrame& s = bottle_scene();
  ReceivedFrame f = frame_captured(7);
  const std::int64_t captured = reference_steady_ns(f, rig.serving);
  rig.poses.add(s.pose, captured - 10'000'000);
  rig.poses.add(s.pose, captured + 10'000'000);
  rig.frames.put(std::move(f));
  rig.planner.step(Milliseconds(0));
  const auto plan = rig.plans.take();
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->timeline.sequence, 7u);
  ASSERT_TRUE(plan->target_world) << plan->reason;
  const PerceptionConfig defaults;
  const FramePerception library = Perception(defaults).run(s.color_bgr, s.depth, s.intrinsics, s.pose);
  EXPECT_LT((plan->target_world->metres - library.plan.target_world.metres).norm(), 1e-9);  // the library's plan
  EXPECT_LT((plan->target_world->metres - s.bottle_center_world.metres).norm(), 0.03);
  ASSERT_EQ(rig.keeper->outcomes.size(), 1u);
  EXPECT_FALSE(rig.keeper->outcomes[0].stale);
  EXPECT_TRUE(rig.keeper->outcomes[0].perception);
  EXPECT_EQ(rig.log.counters().frames_planned, 1u);
}

TEST(FramePlanner, NoPoseNearTheCaptureAStaleFrameAndAnUnwatchedObserver) {
  PlannerRig rig;
  rig.frames.put(frame_captured(1));
  rig.planner.step(Milliseconds(0));
  const auto without_pose = rig.plans.take();
  ASSERT_TRUE(without_pose);
  EXPECT_FALSE(without_pose->target_world);
  EXPECT_EQ(without_pose->reason.rfind("no drone pose within 100 ms", 0), 0u) << without_pose->reason;
  rig.frames.put(frame_captured(2, -2'000'000'000));  // 2 s old
  rig.planner.step(Milliseconds(0));
  EXPECT_FALSE(rig.plans.take());  // never planned
  EXPECT_EQ(rig.log.counters().frames_stale, 1u);
  ASSERT_EQ(rig.keeper->outcomes.size(), 2u);
  EXPECT_TRUE(rig.keeper->outcomes[1].stale);
  EXPECT_EQ(rig.keeper->outcomes[1].planned.reason, "frame too old when the planner took it");
  rig.keeper->wants = false;
  rig.frames.put(frame_captured(3));
  rig.planner.step(Milliseconds(0));
  EXPECT_EQ(rig.keeper->outcomes.size(), 2u);  // nothing built for it
}

struct ResponderRig {
  std::ostringstream out;
  ServerLog log{out};
  ServingConfig serving;
  SharedPoses poses{0.1, PoseAtCapture::interpolate};
  LatestSlot<PlannedFrame> plans;
  LatencyLog latency{""};
  ReplyLog replies{""};
  std::vector<std::unique_ptr<PlanObserver>> observers;
  std::vector<std::string> sent;
  std::unique_ptr<BridgeResponder> responder;
  explicit ResponderRig(const Workspace& workspace = {}) {
    serving.workspace = workspace;
    observers.push_back(std::make_unique<Keeper>());
    responder = std::make_unique<BridgeResponder>(serving, poses, plans, latency, replies, observers, log, false,
                                                  [this](const std::string& d) { sent.push_back(d); });
  }
  BridgeReply last() const {
    return decode_reply({reinterpret_cast<const std::uint8_t*>(sent.back().data()), sent.back().size()});
  }
};

TEST(BridgeResponder, APoseIsAnsweredWithTheNewestPlanAndObserversSeeTheReply) {
  ResponderRig rig;
  PlannedFrame p;
  p.timeline.sequence = 5;
  p.reference_steady_ns = steady_ns();
  p.target_world = Position<WorldFrame>(Eigen::Vector3d(1.0, 2.0, 0.5));
  p.label = "bottle";
  rig.plans.put(p);
  rig.responder->serve({at_x(0.0), Instant::now()});
  ASSERT_EQ(rig.sent.size(), 1u);
  EXPECT_EQ(rig.last().label, "bottle");
  EXPECT_NEAR(rig.last().target.metres.y(), 2.0, 1e-6);
  EXPECT_EQ(rig.log.counters().targets, 1u);
  EXPECT_EQ(rig.latency.size(), 1u);
  EXPECT_EQ(static_cast<Keeper*>(rig.observers[0].get())->replies.size(), 1u);
  EXPECT_TRUE(rig.poses.at(steady_ns()));  // the pose went into the history
  rig.responder->close({at_x(0.0), Instant::now()});
  EXPECT_TRUE(rig.last().is_closing());
  EXPECT_TRUE(rig.log.counters().closing_sent);
}

TEST(BridgeResponder, APoseOutsideTheWorkspaceIsAnsweredNothingNeverUsedAndSaidOnce) {
  Workspace small;
  small.max_m = {10.0, 10.0, 10.0};
  ResponderRig rig(small);
  for (int i = 0; i < 3; ++i) rig.responder->serve({at_x(500.0 + i), Instant::now()});
  ASSERT_EQ(rig.sent.size(), 3u);
  EXPECT_TRUE(rig.last().is_nothing());
  EXPECT_EQ(rig.log.counters().poses_refused, 3u);
  EXPECT_FALSE(rig.poses.at(steady_ns()));  // never used
  const std::string said = rig.out.str();
  EXPECT_EQ(std::count(said.begin(), said.end(), '\n'), 1) << said;  // said once, then counted
}

}  // namespace
}  // namespace swoop
