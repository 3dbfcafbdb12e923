#include "ros2/pose_topic.h"

#include "core/error.h"
#include "rosmsg/ros_messages.h"

namespace swoop::ros2 {

std::pair<DronePose, std::int64_t> pose_of(CdrBytes message, const Instant& received,
                                           const PoseConvention& convention) {
  const PoseStamped p = decode_pose_stamped(message);
  const DronePose pose =
      drone_pose_of(p.pose.position_m, p.pose.orientation.normalized().toRotationMatrix(), convention);
  return {pose, received.steady_of(p.header.stamp_ns)};
}

PoseTopic::PoseTopic(const DdsNodeConfig& node, const std::string& topic, const PoseConvention& convention,
                     OnPose on_pose, OnRefused on_refused)
    : node_(node) {
  node_.subscribe(topic, kPoseStampedType, kSensorDataQos,
                  [convention, on_pose = std::move(on_pose), on_refused = std::move(on_refused)](CdrBytes m) {
                    const Instant received = Instant::now();
                    try {
                      const auto [pose, steady] = pose_of(m, received, convention);
                      on_pose(pose, steady);
                    } catch (const Error& e) {
                      on_refused(e.what());
                    }
                  });
}

}  // namespace swoop::ros2
