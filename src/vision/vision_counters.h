#pragma once
// What the vision server has seen and done since it started: its log's
// summary, the live view's status channel, the tests' checks.

#include <cstdint>

namespace swoop {

struct VisionCounters {
  std::uint64_t frames_received = 0, frames_refused = 0, frames_overwritten = 0, frames_stale = 0;
  std::uint64_t frames_from_future = 0;  // refused: stamped more than max_capture_lead_s ahead
  std::uint64_t frames_planned = 0, plans_overwritten = 0;
  std::uint64_t poses = 0, poses_refused = 0, targets = 0, repeats = 0, nothings = 0;
  std::uint64_t bridge_link_resets = 0, frame_link_resets = 0;  // lost links reopened
  std::uint64_t clients_refused = 0;                            // CURVE handshakes from keys not on a link's allow-list
  std::uint64_t unexpected_errors = 0;  // exceptions that escaped a step of a thread: logged, the thread went on
  bool closing_sent = false;
};

}  // namespace swoop
