#pragma once
// What the ROS 2 tests over DDS share: a domain of their own, a listener that keeps every message heard per
// topic; and (rosmsg_tools.h) the official reader's view of bytes we wrote.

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
#include "support/rosmsg_tools.h"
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

}  // namespace swoop::test
