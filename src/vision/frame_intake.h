#pragma once
// The vision server's first thread: frames off the wire (any frame protocol, or
// realsense-ros topics), decoded, into the slot the planner takes the newest
// from. A refused message is said and counted; a frame stamped ahead of this
// machine's clock is refused (said once, then counted: a forger sends them at
// its own rate).

#include "core/latest_slot.h"
#include "transport/frame_link.h"
#include "vision/reply_policy.h"
#include "vision/server_log.h"
#include "vision/vision_config.h"

namespace swoop {

// Where a frame's age counts from: its capture, or its receipt (age_from_receipt), on the wall clock; and that
// instant on the steady clock, placed at receipt, so that a step of the wall clock afterwards ages no frame.
std::int64_t reference_wall_ns(const ReceivedFrame& frame, const ServingConfig& serving);
std::int64_t reference_steady_ns(const ReceivedFrame& frame, const ServingConfig& serving);

class FrameIntake {
 public:
  // `refusals`: the link's CURVE allow-list refusals since the last call (empty without one).
  FrameIntake(FrameReceiver& receiver, const ServingConfig& serving, std::function<std::vector<std::string>()> refusals,
              LatestSlot<ReceivedFrame>& frames, ServerLog& log);
  // One frame, or nothing within `poll`.
  void step(Milliseconds poll);

 private:
  bool stamped_ahead(const ReceivedFrame& frame);

  FrameReceiver& receiver_;
  ServingConfig serving_;
  Freshness freshness_;
  std::function<std::vector<std::string>()> refusals_;
  LatestSlot<ReceivedFrame>& frames_;
  ServerLog& log_;
};

}  // namespace swoop
