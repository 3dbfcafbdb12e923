#pragma once
// The bridge link's messages, byte-compatible with the original system: the
// bridge sends the drone pose in a Vision.Detection; the vision side answers with
// the target, "Nothing" or "closing" in another.

#include <span>
#include <string>

#include "geometry/frames.h"
#include "geometry/mounting.h"

namespace swoop {

// Target found: x, y, z in the world frame (metres), yaw = grasp yaw in degrees, label, confidence.
std::string encode_target(const Position<WorldFrame>& target, double grasp_yaw_deg, const std::string& label,
                          float confidence);
// Zeros and label "Nothing": the bridge keeps its last known position.
std::string encode_nothing();
// Zeros and label "closing": the bridge stops.
std::string encode_closing();

// The drone pose from the bridge (x, y, z in metres; roll, pitch, yaw in radians).
// Throws swoop::Error: oversized_payload (over 1 KiB), corrupt_payload (not a Detection, a pose field missing
// or not finite).
DronePose decode_pose(std::span<const std::uint8_t> bytes);

// The vision side's reply, as the bridge reads it.
struct BridgeReply {
  Position<WorldFrame> target;
  double yaw_deg = 0.0;
  std::string label;
  float confidence = 0.0f;
  bool is_nothing() const { return label == "Nothing"; }
  bool is_closing() const { return label == "closing"; }
};
BridgeReply decode_reply(std::span<const std::uint8_t> bytes);  // throws as decode_pose

// A pose as the bridge encodes it, for the bridge stand-in and tests.
std::string encode_pose(const DronePose& pose);

}  // namespace swoop
