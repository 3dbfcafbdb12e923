#include "vision/view_messages.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "codec/jpeg_codec.h"
#include "core/topic_names.h"
#include "vision/overlay.h"

namespace swoop {

namespace {

Eigen::Quaterniond rotation_of(const Eigen::Matrix3d& linear) { return Eigen::Quaterniond(linear).normalized(); }

std::string centimetres(double metres) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << metres * 100.0 << " cm";
  return s.str();
}

constexpr SceneColor kTargetColor{1.0, 0.1, 0.1, 1.0}, kContactColor{0.1, 0.9, 0.2, 1.0},
    kPlaneColor{0.6, 0.6, 0.7, 0.35}, kTextColor{1.0, 1.0, 1.0, 1.0};

// The plane the target stands on, drawn through the object's lowest point along the plane's normal (found in
// the camera frame: a rigid transform keeps the order of heights).
std::optional<SceneBox> support_plane(const FramePerception& p, const T_world_camera& world_camera) {
  const Instance* target = p.target_instance();
  if (!target || !target->support_up_camera || p.plan.object_cloud.empty()) return std::nullopt;
  const Eigen::Vector3d up_camera = target->support_up_camera->normalized();
  const auto& points = p.plan.object_cloud.points_m;
  const auto lowest = std::min_element(
      points.begin(), points.end(), [&](const auto& a, const auto& b) { return a.dot(up_camera) < b.dot(up_camera); });
  const Eigen::Vector3d up = world_camera.rotate(up_camera);
  const Eigen::Vector3d centre = p.plan.target_world.metres;
  const Eigen::Vector3d foot = centre - up * (centre - (world_camera * Position<CameraFrame>{*lowest}).metres).dot(up);
  return SceneBox{
      foot, Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), up), {0.4, 0.4, 0.002}, kPlaneColor};
}

Scene scene_of(const PlannedFrame& planned, const std::optional<FramePerception>& perception,
               const T_world_camera& world_camera) {
  Scene s{"plan", kWorldFrameId, {}, {}, {}, {}};
  if (!perception || !planned.target_world) return s;  // an empty entity: the last target goes
  const GraspPlan& plan = perception->plan;
  const Eigen::Vector3d centre = planned.target_world->metres;
  s.spheres.push_back({centre, 0.03, kTargetColor});
  std::string label = planned.label + " " + std::to_string(static_cast<int>(planned.confidence * 100)) + "%";
  if (plan.contacts_world) {
    const Eigen::Vector3d a = plan.contacts_world->first.metres, b = plan.contacts_world->second.metres;
    s.spheres.push_back({a, 0.015, kContactColor});
    s.spheres.push_back({b, 0.015, kContactColor});
    s.lines.push_back({{a, b}, 0.004, kContactColor});
    label += ", opening " + centimetres(plan.grasp_width_m);
  }
  s.texts.push_back({centre + Eigen::Vector3d(0, 0, 0.08), label, kTextColor});
  if (auto plane = support_plane(*perception, world_camera)) s.boxes.push_back(*plane);
  return s;
}

struct ChannelInfo {
  const char* topic;
  FoxgloveType type;
};
constexpr std::array<ChannelInfo, kViewChannels.size()> kChannelInfo{
    {{kOverlayTopic, FoxgloveType::compressed_image},
     {kAnnotationsTopic, FoxgloveType::image_annotations},
     {kCloudTopic, FoxgloveType::point_cloud},
     {kSceneTopic, FoxgloveType::scene_update},
     {kTfTopic, FoxgloveType::frame_transforms}}};

}  // namespace

const char* topic_of(ViewChannel channel) { return kChannelInfo[static_cast<std::size_t>(channel)].topic; }
FoxgloveType type_of(ViewChannel channel) { return kChannelInfo[static_cast<std::size_t>(channel)].type; }

std::optional<NamedTransform> world_body_transform(const DronePose& pose, const ViewSettings& c) {
  const T_world_body world_body = world_from_body(pose, c.pose_convention);
  if (!world_body.is_proper_rotation()) return std::nullopt;
  return NamedTransform{kWorldFrameId, kBodyFrameId, world_body.translation_m(), rotation_of(world_body.linear())};
}

std::optional<NamedTransform> body_camera_transform(const ViewSettings& c) {
  // The original mounting maps the camera's axes with a reflection: no rotation can say it, so the viewers get
  // the cloud and the scene in the world frame and no camera frame.
  const T_body_camera body_camera = body_from_camera(c.mounting);
  if (!body_camera.is_proper_rotation()) return std::nullopt;
  return NamedTransform{kBodyFrameId, kCameraFrameId, body_camera.translation_m(), rotation_of(body_camera.linear())};
}

std::vector<NamedTransform> world_transforms(const DronePose& pose, const ViewSettings& c) {
  std::vector<NamedTransform> out;
  for (auto t : {world_body_transform(pose, c), body_camera_transform(c)}) {
    if (t) out.push_back(std::move(*t));
  }
  return out;
}

PointCloud object_cloud_in_world(const FramePerception& perception, const DronePose& pose,
                                 const ViewSettings& settings) {
  const T_world_camera world_camera = world_from_camera(pose, settings.mounting, settings.pose_convention);
  PointCloud cloud = annotated_cloud(perception.plan);
  for (Eigen::Vector3d& p : cloud.points_m) p = (world_camera * Position<CameraFrame>{p}).metres;
  return cloud;
}

const ImageMarks& FrameView::marks() {
  if (!marks_) {
    const FramePerception& p = *perception_;
    const cv::Mat mask = p.target_instance() ? p.target_instance()->mask : cv::Mat();
    marks_ = overlay_marks(mask, p.plan, frame_.intrinsics, p.instances);
  }
  return *marks_;
}

std::vector<std::uint8_t> FrameView::overlay_jpeg() {
  return encode_jpeg_bgr(draw_overlay(frame_.color_bgr, frame_.depth, marks()), settings_.overlay_jpeg_quality);
}

std::optional<MessageBytes> FrameView::message(ViewChannel channel) {
  const std::int64_t stamp = frame_.times.capture_ns;
  switch (channel) {
    case ViewChannel::overlay:
      if (!perception_) return std::nullopt;
      return compressed_image_message(stamp, kCameraFrameId, overlay_jpeg(), "jpeg");
    case ViewChannel::annotations:
      if (!perception_) return std::nullopt;
      return image_annotations_message(stamp, marks());
    case ViewChannel::cloud:
      if (!perception_ || !planned_.target_world) return std::nullopt;
      return point_cloud_message(stamp, kWorldFrameId, object_cloud_in_world(*perception_, planned_.pose, settings_));
    case ViewChannel::scene:
      return scene_update_message(
          stamp, scene_of(planned_, perception_,
                          world_from_camera(planned_.pose, settings_.mounting, settings_.pose_convention)));
    case ViewChannel::transforms:
      if (!perception_) return std::nullopt;  // no pose was found for the frame: nothing to place
      return frame_transforms_message(stamp, world_transforms(planned_.pose, settings_));
  }
  return std::nullopt;
}

}  // namespace swoop
