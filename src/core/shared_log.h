#pragma once
// One log stream written by several threads: each call writes its whole text
// under a lock, so lines never interleave.

#include <mutex>
#include <ostream>
#include <sstream>

namespace swoop {

class SharedLog {
 public:
  explicit SharedLog(std::ostream& out) : out_(out) {}

  template <class... Parts>
  void say(const Parts&... parts) {
    std::ostringstream text;
    (text << ... << parts);
    const std::lock_guard lock(mutex_);
    out_ << text.str() << std::flush;
  }

 private:
  std::ostream& out_;
  std::mutex mutex_;
};

}  // namespace swoop
