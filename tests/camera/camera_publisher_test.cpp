// The publisher against a real receiver on loopback: which frames go out, in
// what order, how a recording is replayed, and the errors of a bad source.

#include "camera/camera_publisher.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <sstream>
#include <thread>

#include "camera/recording_source.h"
#include "core/clock.h"
#include "core/error.h"
#include "recording/frame_recording.h"
#include "support/test_data.h"

namespace swoop {
namespace {

using namespace std::chrono_literals;

CameraIntrinsics small_camera() {
  CameraIntrinsics k;
  k.width_px = 32;
  k.height_px = 24;
  k.fx_px = k.fy_px = 30.0;
  k.cx_px = 16.0;
  k.cy_px = 12.0;
  return k;
}

// A frame whose depth says which it is.
SourceFrame frame_numbered(int n) {
  const CameraIntrinsics k = small_camera();
  return {"frame_" + std::to_string(n), cv::Mat(k.height_px, k.width_px, CV_8UC3, cv::Scalar(10, 20, 30)),
          cv::Mat(k.height_px, k.width_px, CV_16UC1, cv::Scalar(1000 + n)), k};
}

// A receiver on a free loopback port, and a publisher of `config` connected to it.
struct Link {
  std::unique_ptr<FrameReceiver> receiver;
  CameraConfig config;

  explicit Link(CameraConfig c = {}) : config(std::move(c)) {
    FrameLinkConfig link = config.link;
    link.endpoint = "tcp://127.0.0.1:*";
    link.keep_payloads = true;
    receiver = make_frame_receiver(link, small_camera());
    config.link.endpoint = receiver->endpoint();
    config.link.reply_timeout = 2000ms;
    config.fps = 0.0;
  }

  // Runs the publisher over `source` in a thread and receives until it ends.
  std::vector<ReceivedFrame> publish(FrameSource& source, CameraCounters* counters = nullptr) {
    std::atomic<bool> stop{false};
    std::ostringstream log;
    CameraPublisher camera(config, log);
    std::thread sending([&] { camera.run(source, stop); });
    std::vector<ReceivedFrame> received;
    while (auto frame = receiver->receive(1500ms)) received.push_back(std::move(*frame));
    sending.join();
    if (counters) *counters = camera.counters();
    return received;
  }
};

std::vector<std::uint16_t> depth_marks(const std::vector<ReceivedFrame>& frames) {
  std::vector<std::uint16_t> marks;
  for (const ReceivedFrame& f : frames) marks.push_back(f.frame.depth.at<std::uint16_t>(0, 0));
  return marks;
}

TEST(CameraPublisher, SendsEachFrameOfAListOnceInOrderWhenNotLooping) {
  CameraConfig config;
  config.loop = false;
  Link link(config);
  FrameList source({frame_numbered(1), frame_numbered(2), frame_numbered(3)});
  CameraCounters counters;
  const auto received = link.publish(source, &counters);
  EXPECT_EQ(depth_marks(received), (std::vector<std::uint16_t>{1001, 1002, 1003}));
  ASSERT_EQ(received.size(), 3u);
  EXPECT_EQ(received[2].frame.sequence, 3u);
  EXPECT_EQ(counters.sent, 3u);
  EXPECT_EQ(counters.delivered, 3u);
}

TEST(CameraPublisher, StartsTheSourceOverUntilItsFrameCount) {
  CameraConfig config;
  config.max_frames = 5;
  Link link(config);
  FrameList source({frame_numbered(1), frame_numbered(2)});
  const auto received = link.publish(source);
  EXPECT_EQ(depth_marks(received), (std::vector<std::uint16_t>{1001, 1002, 1001, 1002, 1001}));
  ASSERT_EQ(received.size(), 5u);
  EXPECT_EQ(received[4].frame.sequence, 5u);
}

// Two recorded frames 0.3 s apart, from a camera an hour ago.
std::string recording_of_two(const std::string& name) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  FrameRecordingWriter writer(path);
  const std::int64_t an_hour_ago = now_ns() - 3600'000'000'000;
  for (int n = 1; n <= 2; ++n) {
    const SourceFrame f = frame_numbered(n);
    const std::int64_t captured = an_hour_ago + (n - 1) * 300'000'000;
    writer.write(encode_frame(f.color_bgr, f.depth, f.intrinsics, static_cast<std::uint64_t>(n), {captured, captured}));
  }
  return path;
}

TEST(CameraPublisher, ReplaysARecordingAsRecordedStampedAsCapturedNowAtItsRecordedRate) {
  const std::string path = recording_of_two("swoop_publisher_replay.rec");
  CameraConfig config;
  config.loop = false;
  config.recorded_rate = true;
  Link link(config);
  RecordingSource source(path);
  const std::int64_t before = now_ns();
  const auto received = link.publish(source);
  ASSERT_EQ(received.size(), 2u);
  FrameRecordingReader recorded(path);
  for (const ReceivedFrame& f : received) {
    const FrameMessage original = *recorded.next();
    EXPECT_EQ(f.payloads.color, original.color);  // the bytes as recorded, not encoded again
    EXPECT_EQ(f.payloads.depth, original.depth);
    EXPECT_GE(f.frame.times.capture_ns, before);  // restamped: not an hour old
  }
  // Paced by the recorded gap: the second frame cannot have been stamped sooner than 0.3 s after the first.
  EXPECT_GE(received[1].frame.times.capture_ns - received[0].frame.times.capture_ns, 300'000'000);
  std::filesystem::remove(path);
}

TEST(CameraPublisher, RecordedFramesGoOverTheNativeProtocolOnly) {
  const std::string path = recording_of_two("swoop_publisher_imagezmq.rec");
  CameraConfig config;
  config.link.protocol = FrameProtocol::imagezmq;
  config.link.endpoint = "tcp://127.0.0.1:1";
  std::ostringstream log;
  CameraPublisher camera(config, log);
  RecordingSource source(path);
  const std::atomic<bool> stop{false};
  EXPECT_EQ(test::error_code_of([&] { camera.run(source, stop); }), ErrorCode::invalid_argument);
  EXPECT_EQ(camera.counters().sent, 0u);
  std::filesystem::remove(path);
}

TEST(CameraPublisher, AnEmptySourceIsAnError) {
  CameraConfig config;
  config.link.endpoint = "tcp://127.0.0.1:1";
  std::ostringstream log;
  CameraPublisher camera(config, log);
  FrameList empty({});
  const std::atomic<bool> stop{false};
  EXPECT_EQ(test::error_code_of([&] { camera.run(empty, stop); }), ErrorCode::invalid_argument);
}

}  // namespace
}  // namespace swoop
