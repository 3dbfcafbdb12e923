#pragma once
// What a planned frame says in ROS 2's messages, once for both places that carry them: the ROS 2 topics
// (ros2_outputs.h) and the recordings of the ROS 2 profile (run_recorder.h), so the bytes on the wire and in
// the file are the same. Stamped with the frame's capture.

#include <array>
#include <cstddef>
#include <vector>

#include "core/topic_names.h"
#include "rosmsg/ros_messages.h"
#include "vision/plan_observer.h"
#include "vision/reply.h"
#include "vision/view_messages.h"

namespace swoop {

struct Ros2PlanTopic {
  const char* topic;
  const ros2::RosType* type;
  bool sensor_data;  // best effort (the cloud), else reliable
};
enum Ros2PlanChannel : std::size_t { kRos2Estimate, kRos2Detections, kRos2ObjectCloud, kRos2Tf };
inline constexpr std::array<Ros2PlanTopic, 4> kRos2PlanTopics{
    {{kRos2EstimateTopic, &ros2::kPoseStampedType, false},
     {kRos2DetectionsTopic, &ros2::kDetection3DArrayType, false},
     {kRos2ObjectCloudTopic, &ros2::kPointCloud2Type, true},
     {kTfTopic, &ros2::kTfMessageType, false}}};

struct Ros2PlanMessage {
  Ros2PlanChannel channel;
  ros2::CdrBytes cdr;
};

// /tf for a frame a pose was found for; then the estimate, the detection and the cloud of a target, or an empty
// detection array for a frame without one.
std::vector<Ros2PlanMessage> ros2_plan_messages(const PlanOutcome& outcome, const ViewSettings& view);
// /swoop/target: what the bridge was sent, stamped with its frame's capture.
ros2::CdrBytes ros2_target_message(const Reply& reply);

}  // namespace swoop
