// End to end: `swoop vision --ros2` beside the camera and the bridge, heard by
// a Fast DDS participant of the test's own; the targets on the ROS 2 topics are
// the bridge's, and every message type decodes with the official ROS 2
// definitions (@foxglove/rosmsg2-serialization).

#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>

#include "ros2/dds_node.h"
#include "support/npm_tools.h"
#include "support/system_run.h"

namespace swoop {
namespace {

using test::System;
using Json = nlohmann::json;

class Heard {
 public:
  ros2::DdsNode::OnMessage on(const std::string& topic) {
    return [this, topic](ros2::CdrBytes m) {
      std::lock_guard lock(mutex_);
      messages_[topic].push_back(std::move(m));
    };
  }
  std::vector<ros2::CdrBytes> of(const std::string& topic) {
    std::lock_guard lock(mutex_);
    return messages_[topic];
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::vector<ros2::CdrBytes>> messages_;
};

Json official_reading(const char* type, const ros2::CdrBytes& bytes, const std::filesystem::path& dir) {
  const std::string path = (dir / "message.cdr").string();
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  const test::CommandResult result = test::run_node("ros2_cdr.mjs", {"decode", type, path});
  EXPECT_EQ(result.status, 0) << "the official reader refused our " << type;
  return result.status == 0 ? Json::parse(result.output)["message"] : Json();
}

TEST(Ros2Outputs, TheTargetsOnTheRos2TopicsAreTheBridgesAndDecodeWithTheOfficialDefinitions) {
  SWOOP_SKIP_WITHOUT_NPM_TOOLS();
  const int domain = 180 + static_cast<int>(::getpid() % 50);
  ros2::DdsNodeConfig node;
  node.domain_id = domain;
  node.name = "swoop_test_listener";
  ros2::DdsNode listener(node);
  Heard heard;
  listener.subscribe("/swoop/target", ros2::kPoseStampedType, ros2::kDefaultQos, heard.on("target"));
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

  // Each target, found by its capture stamp, is the one the bridge was sent for that frame.
  std::map<std::int64_t, Eigen::Vector3d> sent;
  for (const auto& r : sys.rows("replies.csv")) {
    if (r.at("kind") != "target") continue;
    sent[std::stoll(r.at("frame_captured_ns"))] = {std::stod(r.at("raw_x_m")), std::stod(r.at("raw_y_m")),
                                                    std::stod(r.at("raw_z_m"))};
  }
  std::size_t compared = 0;
  for (const auto& bytes : heard.of("target")) {
    const ros2::PoseStamped pose = ros2::decode_pose_stamped(bytes);
    EXPECT_EQ(pose.header.frame_id, "world");
    const auto found = sent.find(pose.header.stamp_ns);
    if (found == sent.end()) continue;  // a plan the bridge was not asked for in time
    EXPECT_LT((pose.pose.position_m - found->second).norm(), 1e-3);
    ++compared;
  }
  EXPECT_GE(compared, 3u);

  const std::filesystem::path& dir = sys.dir;
  const Json target = official_reading("geometry_msgs/msg/PoseStamped", heard.of("target").back(), dir);
  EXPECT_EQ(target["header"]["frame_id"], "world");
  EXPECT_NEAR(
      std::hypot(target["pose"]["orientation"]["z"].get<double>(), target["pose"]["orientation"]["w"].get<double>()),
      1.0, 1e-9)
      << "the yaw as a rotation about z";
  const Json detections = official_reading("vision_msgs/msg/Detection3DArray", heard.of("detections").back(), dir);
  ASSERT_LE(detections["detections"].size(), 1u);
  if (!detections["detections"].empty()) {
    const Json& d = detections["detections"][0];
    EXPECT_FALSE(d["results"][0]["hypothesis"]["class_id"].get<std::string>().empty());
    EXPECT_GT(d["bbox"]["size"]["z"].get<double>(), 0.01);
  }
  const Json cloud = official_reading("sensor_msgs/msg/PointCloud2", heard.of("cloud").back(), dir);
  EXPECT_EQ(cloud["header"]["frame_id"], "world");
  EXPECT_GT(cloud["width"].get<int>(), 50);
  EXPECT_EQ(cloud["data"][0].get<int>(), cloud["width"].get<int>() * 16);
  const Json tf = official_reading("tf2_msgs/msg/TFMessage", heard.of("tf").back(), dir);
  ASSERT_GE(tf["transforms"].size(), 1u);
  EXPECT_EQ(tf["transforms"][0]["header"]["frame_id"], "world");
  EXPECT_EQ(tf["transforms"][0]["child_frame_id"], "body");
}

}  // namespace
}  // namespace swoop
