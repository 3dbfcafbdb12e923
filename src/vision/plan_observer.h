#pragma once
// Whoever watches what the server plans (the recorder, the live view, the ROS 2
// topics) gets it through one interface: each planned frame as one outcome, each
// reply to the bridge, and a last word at the end. None of them may hold the
// planner or the bridge back: offer() never waits.

#include <memory>
#include <optional>

#include "transport/frame_link.h"
#include "vision/perception.h"
#include "vision/reply.h"
#include "vision/server_log.h"
#include "vision/vision_counters.h"

namespace swoop {

// Whether a reply carries a target the bridge flies to (a new one or the last one repeated).
inline bool carries_target(const Reply& r) {
  return (r.kind == ReplyKind::target || r.kind == ReplyKind::repeat) && r.sent.has_value();
}

// One frame the planner took and what became of it. Copies share the images and the payloads.
struct PlanOutcome {
  DecodedFrame frame;
  std::shared_ptr<const FrameMessage> payloads;  // the message as received when the link kept it; else null
  std::int64_t received_ns = 0;                  // wall clock
  PlannedFrame planned;                          // its target, or the reason there is none; its timeline
  bool stale = false;                            // too old when the planner took it: never planned
  std::optional<FramePerception> perception;     // none: the frame was not segmented (stale, no pose)
  VisionCounters counters;                       // the server's, when it was planned
};

class PlanObserver {
 public:
  virtual ~PlanObserver() = default;
  // Whether it would take an outcome now: none is built while no observer would (a view nobody watches).
  virtual bool wants_outcomes() const { return true; }
  virtual void offer(const PlanOutcome& outcome) = 0;
  // Each reply the bridge was sent, on the bridge's thread: what the drone flies to. Never waits.
  virtual void note_reply(const Reply& reply) { (void)reply; }
  // At the end, after the last offer: files closed, and the counts its own thread kept to itself said.
  virtual void finish(ServerLog& log) = 0;
};

}  // namespace swoop
