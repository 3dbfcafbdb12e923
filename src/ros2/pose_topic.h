#pragma once
// Drone poses from a geometry_msgs/PoseStamped topic (a motion-capture node,
// PX4's bridge), beside or instead of the bridge's: each turned into the drone
// pose by the bridge's Euler convention and placed on the steady clock by its
// stamp, as a frame's capture is. Best effort, so it matches reliable and
// best-effort publishers alike.

#include <functional>
#include <memory>
#include <string>

#include "core/clock.h"
#include "geometry/mounting.h"
#include "ros2/dds_node.h"

namespace swoop::ros2 {

// What a message gives: a pose and its instant on the steady clock.
using OnPose = std::function<void(const DronePose& pose, std::int64_t steady_ns)>;
using OnRefused = std::function<void(const std::string& why)>;  // a message that is not a PoseStamped

// The pose one message carries, received at `received`; throws decode_pose_stamped's errors.
std::pair<DronePose, std::int64_t> pose_of(CdrBytes message, const Instant& received, const PoseConvention& convention);

class PoseTopic {
 public:
  // Throws DdsNode's errors. The callbacks run on Fast DDS's thread.
  PoseTopic(const DdsNodeConfig& node, const std::string& topic, const PoseConvention& convention, OnPose on_pose,
            OnRefused on_refused);

 private:
  DdsNode node_;
};

}  // namespace swoop::ros2
