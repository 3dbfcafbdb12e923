#include "vision/ros2_outputs.h"

#include "core/topic_names.h"
#include "geometry/euler.h"

namespace swoop {

namespace {

ros2::Pose target_pose(const PlannedFrame& p) {
  return {p.target_world->metres, yaw_rotation(degrees_to_radians(p.yaw_deg))};
}

// The target with its class, score and the world-aligned box of its cloud.
ros2::Detection3D detection_of(const PlanOutcome& f, const ros2::Header& header, const PointCloud& cloud) {
  ros2::Detection3D d;
  d.header = header;
  d.class_id = f.planned.label;
  d.score = f.planned.confidence;
  d.pose = target_pose(f.planned);
  if (!cloud.empty()) {
    const Bounds b = bounds(cloud);
    d.size_m = b.max_m - b.min_m;
  }
  d.id = std::to_string(f.planned.timeline.sequence);
  return d;
}

}  // namespace

Ros2Outputs::Ros2Outputs(Ros2OutputsConfig config)
    : config_(std::move(config)),
      node_(config_.node),
      target_(node_.publisher(kRos2TargetTopic, ros2::kPoseStampedType, ros2::kDefaultQos)),
      estimate_(node_.publisher(kRos2EstimateTopic, ros2::kPoseStampedType, ros2::kDefaultQos)),
      detections_(node_.publisher(kRos2DetectionsTopic, ros2::kDetection3DArrayType, ros2::kDefaultQos)),
      cloud_(node_.publisher(kRos2ObjectCloudTopic, ros2::kPointCloud2Type, ros2::kSensorDataQos)),
      tf_(node_.publisher(kTfTopic, ros2::kTfMessageType, ros2::kDefaultQos)) {}

void Ros2Outputs::publish_target(const Reply& r) {
  const ros2::Header header(r.frame_reference_ns, kWorldFrameId);
  target_->publish(
      ros2::encode(ros2::PoseStamped{header, {r.sent->metres, yaw_rotation(degrees_to_radians(r.yaw_deg))}}));
}

void Ros2Outputs::finish(ServerLog& log) {
  log.say("vision: ROS 2: ", frames_not_published(), " frame(s) that could not be published\n");
}

void Ros2Outputs::publish(const PlanOutcome& f) {
  const ros2::Header header(f.planned.timeline.captured_ns, kWorldFrameId);
  if (f.perception) {  // perception ran with a pose found for the frame: there is something to place
    std::vector<ros2::TransformStamped> tf;
    for (const NamedTransform& t : world_transforms(f.planned.pose, config_.view)) {
      tf.push_back({{header.stamp_ns, t.parent_frame}, t.child_frame, t.translation_m, t.rotation});
    }
    tf_->publish(ros2::encode_tf(tf));
  }
  if (!f.perception || !f.planned.target_world) {
    detections_->publish(ros2::encode_detections(header, {}));
    return;
  }
  const PointCloud cloud = object_cloud_in_world(*f.perception, f.planned.pose, config_.view);
  estimate_->publish(ros2::encode(ros2::PoseStamped{header, target_pose(f.planned)}));
  detections_->publish(ros2::encode_detections(header, {detection_of(f, header, cloud)}));
  cloud_->publish(ros2::encode_point_cloud(header, cloud));
}

}  // namespace swoop
