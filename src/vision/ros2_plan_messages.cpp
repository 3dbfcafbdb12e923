#include "vision/ros2_plan_messages.h"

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

ros2::TransformStamped transform_stamped(const NamedTransform& t, std::int64_t stamp_ns) {
  return {{stamp_ns, t.parent_frame}, t.child_frame, t.translation_m, t.rotation};
}

}  // namespace

std::optional<ros2::CdrBytes> ros2_static_transforms(const ViewSettings& view, std::int64_t stamp_ns) {
  const auto mounting = body_camera_transform(view);
  if (!mounting) return std::nullopt;
  return ros2::encode_tf({transform_stamped(*mounting, stamp_ns)});
}

std::vector<Ros2PlanMessage> ros2_plan_messages(const PlanOutcome& f, const ViewSettings& view) {
  std::vector<Ros2PlanMessage> out;
  const ros2::Header header(f.planned.timeline.captured_ns, kWorldFrameId);
  if (f.perception) {  // perception ran with a pose found for the frame: there is something to place
    if (auto t = world_body_transform(f.planned.pose, view)) {
      out.push_back({kRos2Tf, ros2::encode_tf({transform_stamped(*t, header.stamp_ns)})});
    }
  }
  if (!f.perception || !f.planned.target_world) {
    out.push_back({kRos2Detections, ros2::encode_detections(header, {})});
    return out;
  }
  const PointCloud cloud = object_cloud_in_world(*f.perception, f.planned.pose, view);
  out.push_back({kRos2Estimate, ros2::encode(ros2::PoseStamped{header, target_pose(f.planned)})});
  out.push_back({kRos2Detections, ros2::encode_detections(header, {detection_of(f, header, cloud)})});
  out.push_back({kRos2ObjectCloud, ros2::encode_point_cloud(header, cloud)});
  return out;
}

ros2::CdrBytes ros2_target_message(const Reply& r) {
  const ros2::Header header(r.frame_reference_ns, kWorldFrameId);
  return ros2::encode(ros2::PoseStamped{header, {r.sent->metres, yaw_rotation(degrees_to_radians(r.yaw_deg))}});
}

}  // namespace swoop
