#pragma once
// One CSV row per reply to the bridge: what was answered, from which frame and pose, and why.

#include <cstdint>
#include <fstream>
#include <string>

#include "vision/reply.h"

namespace swoop {

class ReplyLog {
 public:
  // No file for an empty path. Throws swoop::Error(unreadable_file) when the file cannot be written.
  explicit ReplyLog(const std::string& path);
  void add(const Reply& r, std::int64_t replied_wall_ns);

 private:
  void put(const std::optional<Position<WorldFrame>>& p);
  std::ofstream out_;
};

}  // namespace swoop
