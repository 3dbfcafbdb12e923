#pragma once
// What a planned frame says in ROS 2's messages, once for both places that carry them: the ROS 2 topics
// (ros2_outputs.h) and the recordings of the ROS 2 profile (run_recorder.h), so the bytes on the wire and in
// the file are the same. Stamped with the frame's capture.

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "core/topic_names.h"
#include "rosmsg/qos.h"
#include "rosmsg/ros_messages.h"
#include "vision/plan_observer.h"
#include "vision/reply.h"
#include "vision/view_messages.h"

namespace swoop {

struct Ros2PlanTopic {
  const char* topic;
  const ros2::RosType* type;
  ros2::Qos qos;
};
enum Ros2PlanChannel : std::size_t { kRos2Estimate, kRos2Detections, kRos2ObjectCloud, kRos2Tf };
inline constexpr std::array<Ros2PlanTopic, 4> kRos2PlanTopics{
    {{kRos2EstimateTopic, &ros2::kPoseStampedType, ros2::kDefaultQos},
     {kRos2DetectionsTopic, &ros2::kDetection3DArrayType, ros2::kDefaultQos},
     {kRos2ObjectCloudTopic, &ros2::kPointCloud2Type, ros2::kSensorDataQos},
     {kTfTopic, &ros2::kTfMessageType, ros2::kDefaultQos}}};

struct Ros2PlanMessage {
  Ros2PlanChannel channel;
  ros2::CdrBytes cdr;
};

// /tf_static: body -> camera, the mounting, when it is a rotation (view_messages.h), stamped `stamp_ns`; sent
// once, with kStaticTransformQos.
std::optional<ros2::CdrBytes> ros2_static_transforms(const ViewSettings& view, std::int64_t stamp_ns);
// /tf (world -> body) for a frame a pose was found for; then the estimate, the detection and the cloud of a target, or
// an empty detection array for a frame without one.
std::vector<Ros2PlanMessage> ros2_plan_messages(const PlanOutcome& outcome, const ViewSettings& view);
// /swoop/target: what the bridge was sent, stamped with its frame's capture.
ros2::CdrBytes ros2_target_message(const Reply& reply);

}  // namespace swoop
