// The ros2msg texts swoop writes into MCAP schemas: the official parser reads each one, and a message decodes
// from it alone exactly as from the official ROS 2 definitions.

#include "rosmsg/message_definitions.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "support/rosmsg_tools.h"

namespace swoop::ros2 {
namespace {

using Json = nlohmann::json;

TEST(MessageDefinitions, EachTypeListsItsFieldsThenEveryTypeItUsesOnce) {
  const std::string pose = message_definition(kPoseStampedType);
  EXPECT_TRUE(pose.starts_with("std_msgs/Header header\nPose pose\n")) << pose;
  for (const char* used : {"MSG: std_msgs/Header\n", "MSG: builtin_interfaces/Time\n", "MSG: geometry_msgs/Pose\n",
                           "MSG: geometry_msgs/Point\n", "MSG: geometry_msgs/Quaternion\n"}) {
    const auto at = pose.find(used);
    EXPECT_NE(at, std::string::npos) << used;
    EXPECT_EQ(pose.find(used, at + 1), std::string::npos) << "twice: " << used;
    EXPECT_EQ(pose.substr(at - 81, 81), std::string(80, '=') + "\n") << used;
  }
  EXPECT_THROW(message_definition(RosType{"nav_msgs/msg/Odometry", "nav_msgs::msg::dds_::Odometry_"}), Error);
}

// Decoded from our text alone, as a reader without ROS would, and from the official definitions: the same message.
void expect_same_reading(const RosType& type, const CdrBytes& bytes) {
  const Json official = test::official_reading(type, bytes);
  const auto dir = test::temp_dir("message_definitions");
  const std::string definition = (dir / "definition.msg").string(), message = (dir / "message.cdr").string();
  std::ofstream(definition) << message_definition(type);
  std::ofstream(message, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  const test::CommandResult ours = test::run_node("ros2_cdr.mjs", {"decode-with", definition, message});
  ASSERT_EQ(ours.status, 0) << type.ros_name << ": the official parser refused our definition\n" << ours.output;
  const Json read = Json::parse(ours.output);
  EXPECT_EQ(read["unread"], 0) << type.ros_name;
  EXPECT_EQ(read["message"], official) << type.ros_name;
}

TEST(MessageDefinitionsOfficial, EveryMessageDecodesFromOurDefinitionAsFromTheOfficialOnes) {
  SWOOP_SKIP_WITHOUT_NPM_TOOLS();
  Image image;
  image.header = {1'700'000'000'000'000'123, "camera"};
  image.height = 1;
  image.width = 2;
  image.encoding = "16UC1";
  image.step = 4;
  image.data = {1, 2, 3, 4};
  expect_same_reading(kImageType, encode(image));
  expect_same_reading(kCompressedImageType, encode(CompressedImage{{7, "camera"}, "jpeg", {9, 8, 7}}));
  CameraInfo info;
  info.header = {5, "camera"};
  info.width = 640;
  info.height = 480;
  info.distortion_model = "plumb_bob";
  info.d = {0.1, -0.2, 0, 0, 0.05};
  info.k = {380, 0, 320, 0, 381, 240, 0, 0, 1};
  info.roi_do_rectify = true;
  expect_same_reading(kCameraInfoType, encode(info));
  expect_same_reading(kPoseStampedType,
                      encode(PoseStamped{{3, "world"}, {{0.1, 0.2, 0.3}, Eigen::Quaterniond(0.5, 0.5, 0.5, 0.5)}}));
  expect_same_reading(kTfMessageType, encode_tf({{{5, "world"}, "body", {1, 2, 3}, Eigen::Quaterniond(1, 0, 0, 0)}}));
  PointCloud cloud;
  cloud.points_m = {{1, 2, 3}};
  cloud.colors_rgb = {{1, 0, 0}};
  expect_same_reading(kPointCloud2Type, encode_point_cloud({9, "world"}, cloud));
  Detection3D d;
  d.header = {11, "world"};
  d.class_id = "bottle";
  d.score = 0.75;
  d.size_m = {0.07, 0.07, 0.2};
  d.id = "42";
  expect_same_reading(kDetection3DArrayType, encode_detections({11, "world"}, {d}));
}

}  // namespace
}  // namespace swoop::ros2
