// Two Fast DDS participants on loopback, ROS 2 names and QoS: messages arrive
// as written, big images too, and a sender cannot make a receiver hold more
// than its cap.

#include "ros2/dds_node.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "core/error.h"
#include "ros2/realsense_receiver.h"
#include "support/ros2_tools.h"

namespace swoop::ros2 {
namespace {

using namespace std::chrono_literals;

DdsNodeConfig on_domain(const char* name) {
  DdsNodeConfig c;
  c.domain_id = test::exclusive_domain();
  c.name = name;
  return c;
}

template <class Condition>
bool within_10s(Condition condition) {
  for (int i = 0; i < 1000; ++i) {
    if (condition()) return true;
    std::this_thread::sleep_for(10ms);
  }
  return false;
}

// Publishes until the topic has been heard: best-effort and late-joining readers miss the first samples.
bool delivered(DdsPublisher& publisher, const CdrBytes& message, test::Heard& heard, const std::string& topic) {
  if (!within_10s([&] { return publisher.matched() > 0; })) return false;
  return within_10s([&] {
    publisher.publish(message);
    std::this_thread::sleep_for(20ms);
    return !heard.of(topic).empty();
  });
}

TEST(DdsNode, APoseArrivesAsWrittenOnTheRosTopic) {
  DdsNode sender(on_domain("swoop_test_sender")), receiver(on_domain("swoop_test_receiver"));
  test::Heard heard;
  receiver.subscribe("/drone/pose", kPoseStampedType, kDefaultQos, heard.on("m"));
  auto publisher = sender.publisher("/drone/pose", kPoseStampedType, kDefaultQos);
  const CdrBytes message = encode(PoseStamped{{42, "world"}, {{1, 2, 3}, Eigen::Quaterniond::Identity()}});
  ASSERT_TRUE(delivered(*publisher, message, heard, "m")) << "no match or no sample within 10 s";
  EXPECT_EQ(heard.of("m").front(), message);
  EXPECT_EQ(decode_pose_stamped(heard.of("m").front()).pose.position_m, Eigen::Vector3d(1, 2, 3));
  EXPECT_GE(receiver.counters().received, 1u);
}

TEST(DdsNode, ACameraSizedImageArrivesWithSensorDataQos) {
  DdsNode sender(on_domain("swoop_test_camera")), receiver(on_domain("swoop_test_vision"));
  test::Heard heard;
  receiver.subscribe("/camera/color/image_raw", kImageType, kSensorDataQos, heard.on("m"));
  auto publisher = sender.publisher("/camera/color/image_raw", kImageType, kSensorDataQos);
  Image image;
  image.header = {7, "camera_color_optical_frame"};
  image.height = 480;
  image.width = 640;
  image.encoding = "rgb8";
  image.step = 640 * 3;
  image.data.resize(640 * 480 * 3);
  for (std::size_t i = 0; i < image.data.size(); ++i) image.data[i] = static_cast<std::uint8_t>(i * 31);
  const CdrBytes message = encode(image);
  ASSERT_TRUE(delivered(*publisher, message, heard, "m"));
  EXPECT_EQ(decode_image(heard.of("m").front()).data, image.data);
}

TEST(DdsNode, AMessageOverTheReceiversCapIsDroppedAndCounted) {
  DdsNodeConfig small = on_domain("swoop_test_small");
  small.max_message_bytes = 1000;
  DdsNode sender(on_domain("swoop_test_big")), receiver(small);
  test::Heard heard;
  receiver.subscribe("/camera/color/compressed", kCompressedImageType, kDefaultQos, heard.on("m"));
  auto publisher = sender.publisher("/camera/color/compressed", kCompressedImageType, kDefaultQos);
  ASSERT_TRUE(within_10s([&] { return publisher->matched() > 0; }));
  publisher->publish(encode(CompressedImage{{1, "c"}, "jpeg", std::vector<std::uint8_t>(5000)}));
  EXPECT_TRUE(within_10s([&] { return receiver.counters().refused > 0; }));
  const CdrBytes fits = encode(CompressedImage{{2, "c"}, "jpeg", std::vector<std::uint8_t>(10)});
  ASSERT_TRUE(delivered(*publisher, fits, heard, "m")) << "still served after the refusal";
  EXPECT_EQ(heard.of("m").back(), fits);
}

// The vision server prints what the node drops (its summary's link events): a camera's samples over the cap.
TEST(RealsenseReceiver, SamplesOverTheCapAreSaidAsLinkEvents) {
  RealsenseReceiverConfig config;
  config.node = on_domain("swoop_test_vision");
  config.node.max_message_bytes = 1000;
  const auto receiver = make_realsense_receiver(config);
  DdsNode camera(on_domain("swoop_test_camera"));
  auto publisher = camera.publisher(config.topics.color(), kImageType, kSensorDataQos);
  ASSERT_TRUE(within_10s([&] { return publisher->matched() > 0; }));
  Image image;
  image.header = {1, "camera_color_optical_frame"};
  image.height = image.width = 40;
  image.encoding = "rgb8";
  image.step = 120;
  image.data.resize(40 * 120);
  std::vector<std::string> said;
  ASSERT_TRUE(within_10s([&] {
    publisher->publish(encode(image));
    said = receiver->take_link_resets();
    return !said.empty();
  }));
  EXPECT_NE(said.front().find("over the 1000-byte cap dropped"), std::string::npos) << said.front();
}

// As tf2_ros's static broadcaster and listener: a subscriber that comes after the message was written still gets
// it (transient local); a volatile one beside it does not, so the durability is what delivered it.
TEST(DdsNode, ATransientLocalMessageReachesASubscriberThatJoinsLater) {
  DdsNode sender(on_domain("swoop_test_static")), late(on_domain("swoop_test_late"));
  auto publisher = sender.publisher("/tf_static", kTfMessageType, kStaticTransformQos);
  const CdrBytes message = encode_tf({{{5, "body"}, "camera", {0.1, 0, 0}, Eigen::Quaterniond::Identity()}});
  publisher->publish(message);
  std::this_thread::sleep_for(500ms);
  test::Heard heard;
  late.subscribe("/tf_static", kTfMessageType, kDefaultQos, heard.on("volatile"));
  late.subscribe("/tf_static", kTfMessageType, kStaticTransformQos, heard.on("latched"));
  ASSERT_TRUE(within_10s([&] { return !heard.of("latched").empty(); })) << "the late subscriber got nothing";
  EXPECT_EQ(heard.of("latched"), std::vector<CdrBytes>{message}) << "once, as written";
  std::this_thread::sleep_for(500ms);
  EXPECT_TRUE(heard.of("volatile").empty());
}

TEST(DdsNode, ATopicKeepsOneTypeAndNamesMustBeRosTopics) {
  DdsNode node(on_domain("swoop_test_types"));
  auto pose = node.publisher("/target", kPoseStampedType, kDefaultQos);
  EXPECT_THROW(node.publisher("/target", kImageType, kDefaultQos), Error);
  EXPECT_THROW(node.publisher("target", kPoseStampedType, kDefaultQos), Error);
  EXPECT_EQ(pose->matched(), 0u);
}

// ROS 2's two variables as rcl reads them: ROS_LOCALHOST_ONLY=1 wins, an unknown range is localhost.
TEST(Discovery, TheEnvironmentSaysHowFarParticipantsLookAsRos2ReadsIt) {
  EXPECT_EQ(discovery_from(nullptr, nullptr).range, DiscoveryRange::subnet);
  EXPECT_TRUE(discovery_from(nullptr, "").said.empty());
  EXPECT_EQ(discovery_from("0", nullptr).range, DiscoveryRange::subnet);
  EXPECT_EQ(discovery_from("1", nullptr).range, DiscoveryRange::localhost);
  EXPECT_EQ(discovery_from("1", "SUBNET").range, DiscoveryRange::localhost);
  EXPECT_EQ(discovery_from(nullptr, "LOCALHOST").range, DiscoveryRange::localhost);
  EXPECT_EQ(discovery_from(nullptr, "OFF").range, DiscoveryRange::off);
  EXPECT_EQ(discovery_from(nullptr, "SUBNET").range, DiscoveryRange::subnet);
  EXPECT_EQ(discovery_from(nullptr, "SYSTEM_DEFAULT").range, DiscoveryRange::subnet);
  const Discovery odd = discovery_from("", "subnet");
  EXPECT_EQ(odd.range, DiscoveryRange::localhost);
  EXPECT_NE(describe(odd).find("is not OFF, LOCALHOST"), std::string::npos) << describe(odd);
  EXPECT_EQ(describe(discovery_from("1", nullptr)), "discovery on this machine only (ROS_LOCALHOST_ONLY=1)");
}

// Off: a participant hears no other, even in its own process; localhost: it still hears one beside it.
TEST(Discovery, OffHearsNobodyAndLocalhostHearsThisMachine) {
  for (const DiscoveryRange range : {DiscoveryRange::off, DiscoveryRange::localhost}) {
    DdsNodeConfig a = on_domain("discovery_a"), b = on_domain("discovery_b");
    a.discovery.range = range;
    DdsNode sender(a), receiver(b);
    test::Heard heard;
    receiver.subscribe("/swoop/target", kPoseStampedType, kDefaultQos, heard.on("t"));
    auto publisher = sender.publisher("/swoop/target", kPoseStampedType, kDefaultQos);
    if (range == DiscoveryRange::localhost) {
      EXPECT_TRUE(within_10s([&] { return publisher->matched() > 0; })) << describe(a.discovery);
    } else {
      std::this_thread::sleep_for(3s);  // two of Fast DDS's announcement periods and more
      EXPECT_EQ(publisher->matched(), 0u) << describe(a.discovery);
    }
  }
}

}  // namespace
}  // namespace swoop::ros2
