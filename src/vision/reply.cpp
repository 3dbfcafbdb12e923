#include "vision/reply.h"

#include <iomanip>
#include <sstream>

#include "wire/detection_message.h"

namespace swoop {

Reply reply_about(const PlannedFrame& p, ReplyKind kind) {
  Reply r;
  r.kind = kind;
  r.frame_sequence = p.timeline.sequence;
  r.frame_reference_ns = p.reference_wall_ns;
  r.pose = p.pose;
  r.yaw_deg = p.yaw_deg;
  r.label = p.label;
  r.confidence = p.confidence;
  return r;
}

std::string encode(const Reply& r) {
  if (r.kind == ReplyKind::closing) return encode_closing();
  if (!r.sent) return encode_nothing();
  return encode_target(*r.sent, r.yaw_deg, r.label, r.confidence);
}

std::string milliseconds(double seconds) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(0) << seconds * 1000.0;
  return text.str();
}

}  // namespace swoop
