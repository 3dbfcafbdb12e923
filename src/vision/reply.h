#pragma once
// What the vision server answers the bridge, and the planned frame it answers from.

#include <cstdint>
#include <optional>
#include <string>

#include "core/enum_names.h"
#include "geometry/frames.h"
#include "geometry/mounting.h"
#include "vision/latency.h"

namespace swoop {

enum class ReplyKind { target, repeat, nothing, closing };
inline constexpr EnumNames<ReplyKind, 4> kReplyKindNames{{{{ReplyKind::target, "target"},
                                                           {ReplyKind::repeat, "repeat"},
                                                           {ReplyKind::nothing, "nothing"},
                                                           {ReplyKind::closing, "closing"}}},
                                                         "reply kind"};

// One frame, planned with the drone pose at its capture time; answered when the bridge next asks.
struct PlannedFrame {
  FrameTimeline timeline;
  // Capture (or receipt) time, on the steady clock: the frame's age and its pose are taken here.
  std::int64_t reference_steady_ns = 0;
  std::int64_t reference_wall_ns = 0;  // the same, as stamped (for the reply log)
  DronePose pose;                      // interpolated at the reference time
  std::optional<Position<WorldFrame>> target_world;
  std::string reason;  // why there is no target
  double yaw_deg = 0.0;
  std::string label;
  float confidence = 0.0f;
};

struct Reply {
  ReplyKind kind = ReplyKind::nothing;
  std::string reason;
  std::uint64_t frame_sequence = 0;
  std::int64_t frame_reference_ns = 0;  // wall clock
  DronePose pose;                       // the pose the target was placed with (the request's otherwise)
  std::optional<Position<WorldFrame>> raw, sent;
  std::int64_t sent_ns = 0;  // wall clock, when it left for the bridge
  double yaw_deg = 0.0;
  std::string label;
  float confidence = 0.0f;
};

// A reply about one planned frame: which frame, its pose and, when it has a target, what the target is.
Reply reply_about(const PlannedFrame& p, ReplyKind kind);
// The Detection bytes the bridge gets (wire/detection_message.h).
std::string encode(const Reply& r);
// "437": seconds as whole milliseconds, for reasons and log lines.
std::string milliseconds(double seconds);

}  // namespace swoop
