// End to end over Fast DDS on loopback: `swoop vision --ros2` beside the camera
// and the bridge, heard by a participant of the test's own (the targets on the
// ROS 2 topics are the bridge's, and every message type decodes with the
// official ROS 2 definitions, @foxglove/rosmsg2-serialization); and vision fed
// by this test as realsense-ros would feed it (frames, CameraInfo, a pose topic).

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "codec/compressed_depth.h"
#include "codec/jpeg_codec.h"
#include "ros2/dds_node.h"
#include "ros2/realsense_receiver.h"
#include "sources/open_frame_source.h"
#include "support/npm_tools.h"
#include "support/ros2_frames.h"
#include "support/ros2_tools.h"
#include "support/system_run.h"
#include "support/test_data.h"
#include "vision/perception.h"

namespace swoop {
namespace {

using test::System;
using Json = nlohmann::json;

// The test's own participant, listening to vision's topics.
ros2::DdsNodeConfig listener_on(int domain) {
  ros2::DdsNodeConfig node;
  node.domain_id = domain;
  node.name = "swoop_test_listener";
  return node;
}

TEST(Ros2Outputs, TheTargetsOnTheRos2TopicsAreTheBridgesAndDecodeWithTheOfficialDefinitions) {
  SWOOP_SKIP_WITHOUT_NPM_TOOLS();
  const int domain = test::exclusive_domain();
  ros2::DdsNode listener(listener_on(domain));
  test::Heard heard;
  listener.subscribe("/swoop/target", ros2::kPoseStampedType, ros2::kDefaultQos, heard.on("target"));
  listener.subscribe("/swoop/estimate", ros2::kPoseStampedType, ros2::kDefaultQos, heard.on("estimate"));
  listener.subscribe("/swoop/detections", ros2::kDetection3DArrayType, ros2::kDefaultQos, heard.on("detections"));
  listener.subscribe("/swoop/object_cloud", ros2::kPointCloud2Type, ros2::kSensorDataQos, heard.on("cloud"));
  listener.subscribe("/tf", ros2::kTfMessageType, ros2::kDefaultQos, heard.on("tf"));

  System sys("system_ros2", test::Links::plain);
  auto bridge = sys.bridge("bridge.csv");
  auto vision = sys.vision("replies.csv", {"--ros2", "--ros2-domain", std::to_string(domain)});
  auto camera = sys.camera("camera.log");
  ASSERT_TRUE(sys.more("replies.csv", "kind", "target", 10)) << vision->log();
  ASSERT_TRUE(test::eventually(
      [&] { return heard.of("target").size() >= 5 && heard.of("cloud").size() >= 3 && heard.of("tf").size() >= 5; },
      15.0))
      << "heard " << heard.of("target").size() << " targets, " << heard.of("cloud").size() << " clouds, "
      << heard.of("tf").size() << " tf\n"
      << vision->log();
  for (auto* p : {camera.get(), vision.get(), bridge.get()}) p->signal(SIGTERM);
  for (auto* p : {camera.get(), vision.get(), bridge.get()}) p->wait(10);
  EXPECT_NE(vision->log().find("ROS 2 topics"), std::string::npos);

  // Each target, found by its frame's capture stamp, is one the bridge was sent about that frame, as sent.
  const auto sent = test::targets_sent_by(sys.rows("replies.csv"), "frame_captured_ns");
  std::size_t compared = 0;
  for (const auto& bytes : heard.of("target")) {
    const ros2::PoseStamped pose = ros2::decode_pose_stamped(bytes);
    EXPECT_EQ(pose.header.frame_id, "world");
    const std::optional<bool> was_sent =
        test::is_a_target_sent(sent, std::to_string(pose.header.stamp_ns), pose.pose.position_m);
    if (!was_sent) continue;  // the CSV not yet flushed for it
    EXPECT_TRUE(*was_sent) << "a target the bridge was never sent, frame captured at " << pose.header.stamp_ns;
    ++compared;
  }
  EXPECT_GE(compared, 3u);
  EXPECT_FALSE(heard.of("estimate").empty()) << "each frame's own estimate, apart";

  const Json target = test::official_reading(ros2::kPoseStampedType, heard.of("target").back(), test::kRtpsPadding);
  EXPECT_EQ(target["header"]["frame_id"], "world");
  EXPECT_NEAR(
      std::hypot(target["pose"]["orientation"]["z"].get<double>(), target["pose"]["orientation"]["w"].get<double>()),
      1.0, 1e-9)
      << "the yaw as a rotation about z";
  // The largest is one with the target (an empty array is a header and a count).
  const auto all_detections = heard.of("detections");
  const auto with_target = std::max_element(all_detections.begin(), all_detections.end(),
                                            [](const auto& a, const auto& b) { return a.size() < b.size(); });
  ASSERT_NE(with_target, all_detections.end());
  const Json detections = test::official_reading(ros2::kDetection3DArrayType, *with_target, test::kRtpsPadding);
  ASSERT_EQ(detections["detections"].size(), 1u);
  const Json& d = detections["detections"][0];
  EXPECT_FALSE(d["results"][0]["hypothesis"]["class_id"].get<std::string>().empty());
  EXPECT_GT(d["bbox"]["size"]["z"].get<double>(), 0.01);
  const Json cloud = test::official_reading(ros2::kPointCloud2Type, heard.of("cloud").back(), test::kRtpsPadding);
  EXPECT_EQ(cloud["header"]["frame_id"], "world");
  EXPECT_GT(cloud["width"].get<int>(), 50);
  EXPECT_EQ(cloud["data"][0].get<int>(), cloud["width"].get<int>() * 16);
  const Json tf = test::official_reading(ros2::kTfMessageType, heard.of("tf").back(), test::kRtpsPadding);
  ASSERT_GE(tf["transforms"].size(), 1u);
  EXPECT_EQ(tf["transforms"][0]["header"]["frame_id"], "world");
  EXPECT_EQ(tf["transforms"][0]["child_frame_id"], "body");
}

ros2::Image image_of(const cv::Mat& m, const char* encoding, const ros2::Header& header) {
  ros2::Image i;
  i.header = header;
  i.height = static_cast<std::uint32_t>(m.rows);
  i.width = static_cast<std::uint32_t>(m.cols);
  i.encoding = encoding;
  i.step = static_cast<std::uint32_t>(m.cols * m.elemSize());
  const cv::Mat packed = m.isContinuous() ? m : m.clone();
  i.data.assign(packed.data, packed.data + packed.total() * packed.elemSize());
  return i;
}

// realsense-ros's topics, from the synthetic frames, with a mocap-like pose topic beside.
// A user's Fast DDS profile is where vision's participants start: here its default participant ignores every other
// process, so a listener beside it hears nothing while vision plans (a profile ignored, it heard them at once).
TEST(Ros2Outputs, TheUsersFastDdsProfileIsWhereTheParticipantsStart) {
  const int domain = test::exclusive_domain();
  ros2::DdsNode listener(listener_on(domain));
  test::Heard heard;
  listener.subscribe("/swoop/estimate", ros2::kPoseStampedType, ros2::kDefaultQos, heard.on("estimate"));

  System sys("system_ros2_profile", test::Links::plain);
  const std::string profile = (sys.dir / "profile.xml").string();
  std::ofstream(profile) << R"(<?xml version="1.0" encoding="UTF-8" ?>
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <participant profile_name="alone" is_default_profile="true">
    <rtps>
      <builtin>
        <discovery_config>
          <ignoreParticipantFlags>FILTER_DIFFERENT_PROCESS</ignoreParticipantFlags>
        </discovery_config>
      </builtin>
    </rtps>
  </participant>
</profiles>
)";
  auto bridge = sys.bridge("bridge.csv");
  auto vision = sys.vision("replies.csv", {"--ros2", "--ros2-domain", std::to_string(domain)}, "vision",
                           {"FASTRTPS_DEFAULT_PROFILES_FILE=" + profile});
  auto camera = sys.camera("camera.log");
  ASSERT_TRUE(sys.more("replies.csv", "kind", "target", 30, 45.0)) << vision->log();  // two seconds of plans, unloaded
  EXPECT_TRUE(heard.of("estimate").empty()) << "the profile's participant heard from another process";
  for (auto* p : {camera.get(), vision.get(), bridge.get()}) p->signal(SIGTERM);
  for (auto* p : {camera.get(), vision.get(), bridge.get()}) p->wait(10);
}

class RealsenseRosStandIn {
 public:
  RealsenseRosStandIn(int domain, bool compressed, std::vector<SourceFrame> frames)
      : node_(config(domain)), compressed_(compressed), frames_(std::move(frames)) {
    const ros2::RealsenseTopics topics{"/camera/camera", compressed};
    const ros2::RosType& image = compressed ? ros2::kCompressedImageType : ros2::kImageType;
    color_ = node_.publisher(topics.color(), image, ros2::kSensorDataQos);
    depth_ = node_.publisher(topics.depth(), image, ros2::kSensorDataQos);
    info_ = node_.publisher(topics.info(), ros2::kCameraInfoType, ros2::kSensorDataQos);
    pose_ = node_.publisher("/drone/pose", ros2::kPoseStampedType, ros2::kSensorDataQos);
    thread_ = std::thread([this] { publish(); });
  }
  ~RealsenseRosStandIn() {
    stop_ = true;
    thread_.join();
  }
  // The frame published with this stamp.
  const SourceFrame* frame_at(std::int64_t stamp_ns) {
    std::lock_guard lock(mutex_);
    const auto found = published_.find(stamp_ns);
    return found == published_.end() ? nullptr : &frames_[found->second];
  }

 private:
  static ros2::DdsNodeConfig config(int domain) {
    ros2::DdsNodeConfig c;
    c.domain_id = domain;
    c.name = "realsense_ros_stand_in";
    return c;
  }

  void publish() {
    for (std::size_t n = 0; !stop_; ++n) {
      const SourceFrame& f = frames_[n % frames_.size()];
      const std::int64_t stamp = now_ns();
      {
        std::lock_guard lock(mutex_);
        published_[stamp] = n % frames_.size();
      }
      const ros2::Header color_header(stamp, "camera_color_optical_frame");
      pose_->publish(ros2::encode(
          ros2::PoseStamped{{stamp, "world"}, {test::stand_in_pose().position_m, Eigen::Quaterniond::Identity()}}));
      info_->publish(ros2::encode(ros2::camera_info_of(f.intrinsics, color_header)));
      if (compressed_) {
        const auto depth = encode_compressed_depth(f.depth, {CompressedDepthCodec::rvl});
        color_->publish(ros2::encode(
            ros2::CompressedImage{color_header, "rgb8; jpeg compressed bgr8", encode_jpeg_bgr(f.color_bgr, 95)}));
        depth_->publish(ros2::encode(ros2::CompressedImage{color_header, depth.format, depth.data}));
      } else {
        cv::Mat rgb;
        cv::cvtColor(f.color_bgr, rgb, cv::COLOR_BGR2RGB);
        color_->publish(ros2::encode(image_of(rgb, "rgb8", color_header)));
        depth_->publish(ros2::encode(image_of(f.depth, "16UC1", color_header)));
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(66));
    }
  }

  ros2::DdsNode node_;
  bool compressed_;
  std::unique_ptr<ros2::DdsPublisher> color_, depth_, info_, pose_;
  const std::vector<SourceFrame> frames_;
  std::mutex mutex_;
  std::map<std::int64_t, std::size_t> published_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// Vision fed by the stand-in; each target it publishes is compared with the library's plan on the frame of that
// stamp, with the intrinsics vision read from the CameraInfo.
void expect_library_targets(const std::vector<SourceFrame>& frames, bool compressed, int domain,
                            const std::string& name, std::size_t at_least) {
  ros2::DdsNode listener(listener_on(domain));
  test::Heard heard;
  // Each frame's own estimate: the library's plan of that frame (the target topic carries the smoothed one).
  listener.subscribe("/swoop/estimate", ros2::kPoseStampedType, ros2::kDefaultQos, heard.on("target"));
  RealsenseRosStandIn camera(domain, compressed, frames);

  System sys(name, test::Links::plain);
  std::vector<std::string> args{"--ros2-camera", "/camera/camera", "--ros2-pose",         "/drone/pose",
                                "--ros2",        "--ros2-domain",  std::to_string(domain)};
  if (compressed) args.push_back("--ros2-compressed");
  auto vision = sys.vision("replies.csv", args);
  ASSERT_TRUE(test::eventually([&] { return heard.of("target").size() >= at_least; }, 30.0)) << vision->log();
  vision->signal(SIGTERM);
  vision->wait(10);
  EXPECT_NE(vision->log().find("drone poses from the ROS 2 topic /drone/pose"), std::string::npos) << vision->log();

  const PerceptionConfig defaults;
  Perception library(defaults);
  std::size_t compared = 0;
  for (const auto& bytes : heard.of("target")) {
    const ros2::PoseStamped target = ros2::decode_pose_stamped(bytes);
    const SourceFrame* f = camera.frame_at(target.header.stamp_ns);
    ASSERT_NE(f, nullptr) << "a target stamped with no published frame's stamp";
    // Raw images arrive bit for bit; JPEG colour moves the geometric segmenter's mask by a pixel here and there.
    EXPECT_LT((target.pose.position_m - test::library_target(library, *f)).norm(), compressed ? 5e-3 : 1e-6) << f->name;
    ++compared;
  }
  EXPECT_GE(compared, at_least);
}

class FromRealsenseRos : public ::testing::TestWithParam<bool> {};

TEST_P(FromRealsenseRos, FramesAndPosesFromRos2TopicsGiveTheLibrarysTargets) {
  const bool compressed = GetParam();
  expect_library_targets(load_frame_source("synthetic"), compressed, test::exclusive_domain(),
                         compressed ? "system_ros2_in_compressed" : "system_ros2_in", 5);
}

TEST(FromRealsenseRosData, TheRealRecordingsThroughRos2TopicsGiveTheLibrarysTargets) {
  SWOOP_SKIP_WITHOUT_DATA();
  expect_library_targets(load_frame_source("data:" + test::data_dir()), false, test::exclusive_domain(),
                         "system_ros2_in_data", 3);
}

INSTANTIATE_TEST_SUITE_P(RawAndImageTransport, FromRealsenseRos, ::testing::Values(false, true));

// Samples over the cap are never reassembled (a reader's pools are fixed at the cap): three 200 MiB images on the
// camera's topic leave vision's memory within tens of MiB of where it was (it grew 207 MiB before), and the
// camera's frames still get in.
TEST(FromRealsenseRosHostile, SamplesOverTheCapAreNeverReassembled) {
  const int domain = test::exclusive_domain();
  System sys("system_ros2_oversize", test::Links::plain);
  auto vision = sys.vision("replies.csv", {"--ros2-camera", "/camera/camera", "--ros2-domain", std::to_string(domain)});
  ASSERT_TRUE(test::eventually([&] { return vision->status_kib("VmRSS") > 0; }, 10.0));
  ros2::DdsNodeConfig node;
  node.domain_id = domain;
  node.name = "oversize_sender";
  ros2::DdsNode sender(node);
  auto color = sender.publisher("/camera/camera/color/image_raw", ros2::kImageType, ros2::kSensorDataQos);
  ASSERT_TRUE(test::eventually([&] { return color->matched() > 0; }, 15.0)) << vision->log();
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const long before_kib = vision->status_kib("VmRSS");
  ros2::Image image;
  image.header = {now_ns(), "camera_color_optical_frame"};
  image.width = 640;
  image.height = 480;
  image.encoding = "rgb8";
  image.step = 640 * 3;
  image.data.assign(200u << 20, 7);
  const ros2::CdrBytes huge = ros2::encode(image);
  for (int i = 0; i < 3; ++i) {
    color->publish(huge);
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const long peak_growth_mib = (vision->status_kib("VmHWM") - before_kib) / 1024;
  image.data.assign(640u * 480 * 3, 7);  // a frame as a camera sends it
  for (int i = 0; i < 5; ++i) {
    color->publish(ros2::encode(image));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  vision->signal(SIGTERM);
  EXPECT_EQ(vision->wait(10), 0) << vision->log();
  std::cout << "vision's peak grew " << peak_growth_mib << " MiB under three 200 MiB samples\n";
  EXPECT_LT(peak_growth_mib, 100) << vision->log();
  const std::string log = vision->log();
  const auto summary = log.rfind("ROS 2 camera: ");
  ASSERT_NE(summary, std::string::npos) << log;
  EXPECT_NE(log.substr(summary, 20), "ROS 2 camera: 0 colo") << "the camera's frames still get in";
}

}  // namespace
}  // namespace swoop
