#include "wire/detection_message.h"

#include <gtest/gtest.h>

#include "support/test_data.h"

namespace swoop {
namespace {

using test::bytes_of;

std::string hex(const std::string& s) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (unsigned char c : s) out += std::string{digits[c >> 4], digits[c & 15]};
  return out;
}

TEST(DetectionMessage, NothingIsTheOriginalsExact29Bytes) {
  const std::string nothing = encode_nothing();
  ASSERT_EQ(nothing.size(), 29u);
  EXPECT_EQ(hex(nothing), "0d0000000015000000001d000000003a074e6f7468696e674500000000");
}

TEST(DetectionMessage, ClosingAndTargetDecodeAsTheBridgeReadsThem) {
  const BridgeReply closing = decode_reply(bytes_of(encode_closing()));
  EXPECT_TRUE(closing.is_closing());
  EXPECT_EQ(closing.target.metres, Eigen::Vector3d::Zero());
  const BridgeReply target = decode_reply(bytes_of(encode_target({{1.25, -0.5, 0.125}}, 42.5, "bottle", 0.75f)));
  EXPECT_EQ(target.label, "bottle");
  EXPECT_EQ(target.target.metres, Eigen::Vector3d(1.25, -0.5, 0.125));  // exact in float
  EXPECT_DOUBLE_EQ(target.yaw_deg, 42.5);
  EXPECT_FLOAT_EQ(target.confidence, 0.75f);
  EXPECT_FALSE(target.is_nothing());
}

TEST(DetectionMessage, PoseRoundTripsInFloat) {
  DronePose pose;
  pose.position_m = {0.5, -1.5, 1.25};
  pose.attitude = {0.125, -0.25, 1.5};
  const DronePose back = decode_pose(bytes_of(encode_pose(pose)));
  EXPECT_EQ(back.position_m, pose.position_m);
  EXPECT_DOUBLE_EQ(back.attitude.pitch_rad, -0.25);
  EXPECT_DOUBLE_EQ(back.attitude.yaw_rad, 1.5);
}

TEST(DetectionMessage, MalformedIncompleteOrOversizedMessagesAreNamedErrors) {
  const std::string garbage = "\xff\xff\xff\xff\x0f";
  EXPECT_EQ(test::error_code_of([&] { decode_pose(bytes_of(garbage)); }), ErrorCode::corrupt_payload);
  std::string message;
  EXPECT_EQ(test::error_code_of([&] { decode_pose(bytes_of(encode_nothing())); }, &message),
            ErrorCode::corrupt_payload);
  EXPECT_NE(message.find("'roll'"), std::string::npos);
  DronePose nan_pose;
  nan_pose.attitude.yaw_rad = std::nan("");
  EXPECT_EQ(test::error_code_of([&] { decode_pose(bytes_of(encode_pose(nan_pose))); }), ErrorCode::corrupt_payload);
  EXPECT_EQ(test::error_code_of([&] { decode_pose(bytes_of(std::string(2000, '\0'))); }), ErrorCode::oversized_payload);
  EXPECT_EQ(test::error_code_of([&] { decode_reply(bytes_of(encode_pose(DronePose{}))); }), ErrorCode::corrupt_payload);
  const std::string prefix = encode_target({{1, 2, 3}}, 0, "bottle", 1).substr(0, 7);
  EXPECT_EQ(test::error_code_of([&] { decode_reply(bytes_of(prefix)); }), ErrorCode::corrupt_payload);
}

}  // namespace
}  // namespace swoop
