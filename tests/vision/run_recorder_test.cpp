// The vision server's recorder: every frame offered is written or, when the
// queue is full, dropped and counted; what is written replays in order.

#include "vision/run_recorder.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "sim/synthetic_scene.h"
#include "support/npm_tools.h"
#include "support/test_data.h"
#include "vision/vision_config.h"

namespace swoop {
namespace {

PlanOutcome entry_numbered(std::uint64_t n) {
  static const SyntheticFrame f = render_bottle_scene();
  PlanOutcome e;
  e.payloads = std::make_shared<const FrameMessage>(
      encode_frame(f.color_bgr, f.depth, f.intrinsics, n, {1000 + static_cast<std::int64_t>(n), 0}));
  e.frame.sequence = n;
  e.frame.times.capture_ns = 1000 + static_cast<std::int64_t>(n);
  e.frame.depth = f.depth;
  e.received_ns = 2000 + static_cast<std::int64_t>(n);
  e.planned.timeline.sequence = n;
  if (n % 2 == 0) e.planned.target_world = Position<WorldFrame>{{0.1 * static_cast<double>(n), 0.0, 1.0}};
  return e;
}

TEST(RunRecorder, WritesOrDropsEveryOfferedFrameAndWhatItWroteReplaysInOrder) {
  const std::string path = (test::temp_dir("run_recorder") / "run.mcap").string();
  constexpr std::uint64_t kOffered = 40;
  {
    RunRecorder recorder(path, ViewSettings{}, RecordProfile::foxglove,
                         2);  // a queue of two: offered faster than written, some are dropped
    for (std::uint64_t n = 1; n <= kOffered; ++n) recorder.offer(entry_numbered(n));
    recorder.close();
    EXPECT_EQ(recorder.written() + recorder.dropped(), kOffered);
    EXPECT_GE(recorder.written(), 2u);  // at least what the queue held at the close
    recorder.close();                   // a second close does nothing
  }
  FrameMcapReader reader(path);
  std::uint64_t previous = 0, replayed = 0;
  while (const auto frame = reader.next()) {
    const std::uint64_t sequence =
        decode_frame(std::span(reinterpret_cast<const std::uint8_t*>(frame->header.data()), frame->header.size()),
                     frame->color, frame->depth)
            .sequence;
    EXPECT_GT(sequence, previous);  // in the order offered: the oldest were the ones dropped
    previous = sequence;
    ++replayed;
  }
  EXPECT_GE(replayed, 2u);
  EXPECT_EQ(previous, kOffered);  // the newest is never the one dropped
}

TEST(RunRecorder, AFileThatCannotBeCreatedIsANamedError) {
  EXPECT_EQ(test::error_code_of([] { RunRecorder("/nonexistent/dir/run.mcap", ViewSettings{}); }),
            ErrorCode::unreadable_file);
}

// The drone flies to the smoothed target, not each frame's estimate: where the two are centimetres apart, the file's
// /swoop/target holds what the bridge was sent, logged when sent, and /swoop/estimate the frame's own.
TEST(RunRecorder, TargetsAreWhatTheBridgeWasSentAndEachFramesEstimateIsApart) {
  SWOOP_SKIP_WITHOUT_NPM_TOOLS();
  const std::string path = (test::temp_dir("run_recorder_sent") / "run.mcap").string();
  const PlanOutcome e = entry_numbered(2);  // estimated at (0.2, 0, 1)
  {
    RunRecorder recorder(path, ViewSettings{}, RecordProfile::foxglove, 8);
    recorder.offer(e);
    Reply sent;
    sent.kind = ReplyKind::target;
    sent.frame_sequence = 2;
    sent.frame_reference_ns = e.frame.times.capture_ns;
    sent.sent_ns = 9000;
    sent.raw = e.planned.target_world;
    sent.sent = Position<WorldFrame>{{0.25, 0.03, 1.0}};  // 5.8 cm from the estimate
    recorder.note_reply(sent);
    Reply nothing;  // no target: nothing recorded
    recorder.note_reply(nothing);
    recorder.close();
  }
  const test::CommandResult result = test::run_node("mcap_frames.mjs", {path});
  ASSERT_EQ(result.status, 0) << result.output;
  const nlohmann::json topics = nlohmann::json::parse(result.output);
  const auto position = [](const nlohmann::json& m) { return test::xyz_of(m["pose"]["position"]); };
  ASSERT_EQ(topics["/swoop/target"]["messages"].size(), 1u);
  const auto& target = topics["/swoop/target"]["messages"][0];
  EXPECT_EQ(target["sequence"], 2);
  EXPECT_LT((position(target) - Eigen::Vector3d(0.25, 0.03, 1.0)).norm(), 1e-12);
  ASSERT_EQ(topics["/swoop/estimate"]["messages"].size(), 1u);
  EXPECT_LT((position(topics["/swoop/estimate"]["messages"][0]) - Eigen::Vector3d(0.2, 0.0, 1.0)).norm(), 1e-12);
}

// A ROS 2 recording with a mounting a rotation says (config/ros_flu.json): body -> camera once on /tf_static, offered
// reliable and transient local, so that `ros2 bag play` latches it for tf2's late listeners; every channel says its
// QoS (the ros2 profile requires it). With the original mounting, a reflection, there is no /tf_static.
TEST(RunRecorder, ARos2RecordingHasTheMountingOnceOnALatchedTfStatic) {
  SWOOP_SKIP_WITHOUT_NPM_TOOLS();
  const SwoopConfig ros = load_swoop_config(std::string(SWOOP_SOURCE_DIR) + "/config/ros_flu.json");
  const ViewSettings flu{ros.planner.mounting, ros.planner.pose_convention};
  for (const bool rotation : {true, false}) {
    const ViewSettings view = rotation ? flu : ViewSettings{};
    const std::string path = (test::temp_dir("run_recorder_ros2") / "run.mcap").string();
    {
      RunRecorder recorder(path, view, RecordProfile::ros2, 8);
      for (std::uint64_t n = 1; n <= 3; ++n) recorder.offer(entry_numbered(n));
      recorder.close();
    }
    const test::CommandResult result = test::run_node("mcap_ros2.mjs", {path});
    ASSERT_EQ(result.status, 0) << result.output;
    const nlohmann::json topics = nlohmann::json::parse(result.output)["topics"];
    EXPECT_EQ(topics["/swoop/object_cloud"]["qos"], ros2::rosbag2_offered_qos_profiles(ros2::kSensorDataQos));
    EXPECT_EQ(topics["/swoop/target"]["qos"], ros2::rosbag2_offered_qos_profiles(ros2::kDefaultQos));
    if (!rotation) {
      EXPECT_FALSE(topics.contains("/tf_static")) << "a reflection has no transform";
      continue;
    }
    ASSERT_TRUE(topics.contains("/tf_static"));
    EXPECT_EQ(topics["/tf_static"]["qos"], ros2::rosbag2_offered_qos_profiles(ros2::kStaticTransformQos));
    const auto& messages = topics["/tf_static"]["messages"];
    ASSERT_EQ(messages.size(), 1u);
    const auto& t = messages[0]["message"]["transforms"];
    ASSERT_EQ(t.size(), 1u);
    EXPECT_EQ(t[0]["header"]["frame_id"], "body");
    EXPECT_EQ(t[0]["child_frame_id"], "camera");
    const auto mounting = body_camera_transform(view);
    EXPECT_LT((test::xyz_of(t[0]["transform"]["translation"]) - mounting->translation_m).norm(), 1e-12);
    EXPECT_NEAR(t[0]["transform"]["rotation"]["w"].get<double>(), mounting->rotation.w(), 1e-12);
    EXPECT_NEAR(t[0]["transform"]["rotation"]["y"].get<double>(), mounting->rotation.y(), 1e-12);
  }
}

}  // namespace
}  // namespace swoop
