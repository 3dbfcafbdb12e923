#pragma once
// What the ROS 2 tests share: a listener that keeps every message heard per
// topic, and the official reader's view of bytes we wrote (tests/npm/ros2_cdr.mjs:
// @foxglove/rosmsg2-serialization with the ROS 2 definitions).

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ros2/dds_node.h"
#include "support/npm_tools.h"
#include "support/test_data.h"

namespace swoop::test {

// A DDS domain no other test process on this machine uses while this one runs (ctest runs several at once, and
// participants of one domain hear each other): the first of a set of lock files this process can lock, held until
// it ends. Tests within a process run one after another and share it.
inline int exclusive_domain() {
  static const int domain = [] {
    for (int d = 100; d <= 232; ++d) {
      const std::string path = "/tmp/swoop_test_dds_domain_" + std::to_string(d);
      const int fd = ::open(path.c_str(), O_CREAT | O_RDWR, 0666);
      if (fd < 0) continue;
      if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return d;  // the descriptor stays open: the lock with it
      ::close(fd);
    }
    ADD_FAILURE() << "no free DDS domain among 100..232";
    return 0;
  }();
  return domain;
}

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
