#include "vision/server_log.h"

namespace swoop {

void ServerLog::note_link_events(const char* link, const std::string& endpoint, const std::vector<std::string>& events,
                                 std::uint64_t VisionCounters::*counter) {
  for (const std::string& e : events) {
    std::uint64_t total = 0;
    count([&](VisionCounters& c) { total = ++(c.*counter); });
    say("vision: ", link, " link ", endpoint, ": ", e, " (", total, " so far)\n");
  }
}

bool RepeatedLines::should_say(const std::string& kind, Clock::time_point now, std::uint64_t& unsaid) {
  unsaid = 0;
  if (kind == kind_ && now - said_at_ < every_) {
    ++unsaid_;
    return false;
  }
  unsaid = unsaid_;
  kind_ = kind;
  said_at_ = now;
  unsaid_ = 0;
  return true;
}

}  // namespace swoop
