#pragma once
// What the vision server's threads say and count: one log whose lines never
// interleave, the counters they share, the guard around each step of a thread,
// and lines a peer could repeat at its own rate said once, then counted.

#include <chrono>
#include <mutex>
#include <ostream>
#include <string>
#include <vector>

#include "core/shared_log.h"
#include "vision/vision_counters.h"

namespace swoop {

class ServerLog {
 public:
  explicit ServerLog(std::ostream& out) : log_(out) {}

  template <class... Parts>
  void say(const Parts&... parts) {
    log_.say(parts...);
  }
  template <class Change>
  void count(Change&& change) {
    const std::lock_guard lock(mutex_);
    change(counters_);
  }
  VisionCounters counters() const {
    const std::lock_guard lock(mutex_);
    return counters_;
  }

  // The last guard of every thread: whatever escapes one step (an allocation that failed, a library's own
  // exception) is said and counted, and the thread goes on with the next step instead of ending the process.
  template <class Step>
  void guarded(const char* thread, Step&& step) {
    try {
      step();
    } catch (const std::exception& e) {
      count([](VisionCounters& c) { ++c.unexpected_errors; });
      say("vision: ", thread, " thread: unexpected error: ", e.what(), "; going on\n");
    }
  }

  // Links reopened, connections over the bounds dropped, clients not on an allow-list refused: each said, and
  // counted in `counter`.
  void note_link_events(const char* link, const std::string& endpoint, const std::vector<std::string>& events,
                        std::uint64_t VisionCounters::*counter);

 private:
  SharedLog log_;
  mutable std::mutex mutex_;
  VisionCounters counters_;
};

// A kind of line repeated line after line (no frame yet; a bridge sending the same absurd pose at its own rate):
// said once, then counted, and said again with the count at most every `every`. One thread's.
class RepeatedLines {
 public:
  using Clock = std::chrono::steady_clock;
  explicit RepeatedLines(Clock::duration every = std::chrono::seconds(5)) : every_(every) {}
  // Whether to say a line of `kind` now; `unsaid`: the lines of the previous kind held back, to be said first.
  bool should_say(const std::string& kind, Clock::time_point now, std::uint64_t& unsaid);

 private:
  Clock::duration every_;
  std::string kind_;
  Clock::time_point said_at_;
  std::uint64_t unsaid_ = 0;
};

}  // namespace swoop
