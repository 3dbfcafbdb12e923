#pragma once
// The official reader's view of ROS 2 messages we wrote (tests/npm/ros2_cdr.mjs: @foxglove/rosmsg2-serialization
// with the ROS 2 definitions), for the tests of the messages and of everything that carries them.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "rosmsg/ros_messages.h"
#include "support/npm_tools.h"
#include "support/test_data.h"

namespace swoop::test {

inline constexpr std::size_t kRtpsPadding = 3;  // the most a sample off DDS carries beyond its message

// The message as the official reader decodes it (bytes as [length, checksum]); null, with a failure, when it
// refuses them or leaves more than `padding` bytes unread. What we encode has none; a sample off DDS may carry
// up to 3, the RTPS writer's alignment of the payload to 4 bytes.
inline nlohmann::json official_reading(const ros2::RosType& type, const ros2::CdrBytes& bytes,
                                       std::size_t padding = 0) {
  const std::string path = (temp_dir("ros2_cdr") / "message.cdr").string();
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  const CommandResult result = run_node("ros2_cdr.mjs", {"decode", type.ros_name, path});
  EXPECT_EQ(result.status, 0) << "the official reader refused our " << type.ros_name;
  if (result.status != 0) return nullptr;
  const nlohmann::json j = nlohmann::json::parse(result.output);
  EXPECT_LE(j["unread"].get<std::size_t>(), padding) << type.ros_name << ": bytes the official reader did not read";
  return j["message"];
}

}  // namespace swoop::test
