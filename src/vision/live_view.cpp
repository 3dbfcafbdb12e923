#include "vision/live_view.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "codec/jpeg_codec.h"
#include "core/base64.h"
#include "io/foxglove_messages.h"
#include "vision/overlay.h"
#include "vision/plan_json.h"
#include "vision/view_page.h"

namespace swoop {

namespace {

enum Channel : ChannelId { color, depth, overlay, cloud, scene, transforms, target, status, kChannels };

constexpr char kCameraFrame[] = "camera";
constexpr char kBodyFrame[] = "body";
constexpr char kWorldFrame[] = "world";

constexpr char kStatusJsonSchema[] = R"({"title": "swoop.Status", "type": "object", "properties": {
  "plan": {"type": "object"}, "frame_age_ms": {"type": "number"}, "counts": {"type": "object"},
  "last_reply": {"type": "object"}, "view": {"type": "object"}}})";

FoxgloveChannel protobuf_channel(const char* topic, FoxgloveType type) {
  const MessageSchema schema = schema_of(type);
  return {topic, "protobuf", schema.name, base64(schema.descriptor_set), "protobuf"};
}

std::vector<FoxgloveChannel> view_channels() {
  std::vector<FoxgloveChannel> c(kChannels);
  c[color] = protobuf_channel("/camera/color/compressed", FoxgloveType::compressed_image);
  c[depth] = protobuf_channel("/camera/depth/image", FoxgloveType::raw_image);
  c[overlay] = protobuf_channel("/swoop/overlay/compressed", FoxgloveType::compressed_image);
  c[cloud] = protobuf_channel("/swoop/cloud", FoxgloveType::point_cloud);
  c[scene] = protobuf_channel("/swoop/scene", FoxgloveType::scene_update);
  c[transforms] = protobuf_channel("/tf", FoxgloveType::frame_transforms);
  c[target] = protobuf_channel("/swoop/target", FoxgloveType::pose_in_frame);
  c[status] = {"/swoop/status", "json", "swoop.Status", kStatusJsonSchema, "jsonschema"};
  return c;
}

FoxgloveServerConfig with_page(FoxgloveServerConfig config) {
  if (config.page_html.empty()) config.page_html = kViewPageHtml;
  return config;
}

std::string as_text(const MessageBytes& bytes) { return {bytes.begin(), bytes.end()}; }

Eigen::Quaterniond rotation_of(const Eigen::Matrix3d& linear) { return Eigen::Quaterniond(linear).normalized(); }

std::string centimetres(double metres) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << metres * 100.0 << " cm";
  return s.str();
}

constexpr SceneColor kTargetColor{1.0, 0.1, 0.1, 1.0}, kContactColor{0.1, 0.9, 0.2, 1.0},
    kPlaneColor{0.6, 0.6, 0.7, 0.35}, kTextColor{1.0, 1.0, 1.0, 1.0};

// The plane the target stands on, drawn through the object's lowest point along the plane's normal.
std::optional<SceneBox> support_plane(const FramePerception& p, const T_world_camera& world_camera) {
  const Instance* target = p.target_instance();
  if (!target || !target->support_up_camera || p.plan.object_cloud.empty()) return std::nullopt;
  const Eigen::Vector3d up = world_camera.rotate(*target->support_up_camera).normalized();
  const auto& points = p.plan.object_cloud.points_m;
  const auto lowest = std::min_element(points.begin(), points.end(), [&](const auto& a, const auto& b) {
    return (world_camera * Position<CameraFrame>{a}).metres.dot(up) <
           (world_camera * Position<CameraFrame>{b}).metres.dot(up);
  });
  const Eigen::Vector3d centre = p.plan.target_world.metres;
  const Eigen::Vector3d foot = centre - up * (centre - (world_camera * Position<CameraFrame>{*lowest}).metres).dot(up);
  return SceneBox{
      foot, Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), up), {0.4, 0.4, 0.002}, kPlaneColor};
}

Scene scene_of(const ViewedFrame& v, const T_world_camera& world_camera) {
  Scene s{"plan", kWorldFrame, {}, {}, {}, {}};
  if (!v.perception || !v.planned.target_world) return s;  // an empty entity: the last target goes
  const GraspPlan& plan = v.perception->plan;
  const Eigen::Vector3d centre = v.planned.target_world->metres;
  s.spheres.push_back({centre, 0.03, kTargetColor});
  std::string label = v.planned.label + " " + std::to_string(static_cast<int>(v.planned.confidence * 100)) + "%";
  if (plan.contacts_world) {
    const Eigen::Vector3d a = plan.contacts_world->first.metres, b = plan.contacts_world->second.metres;
    s.spheres.push_back({a, 0.015, kContactColor});
    s.spheres.push_back({b, 0.015, kContactColor});
    s.lines.push_back({{a, b}, 0.004, kContactColor});
    label += ", opening " + centimetres(plan.grasp_width_m);
  }
  s.texts.push_back({centre + Eigen::Vector3d(0, 0, 0.08), label, kTextColor});
  if (auto plane = support_plane(*v.perception, world_camera)) s.boxes.push_back(*plane);
  return s;
}

std::vector<NamedTransform> transforms_of(const ViewedFrame& v, const LiveViewConfig& c) {
  std::vector<NamedTransform> out;
  const T_world_body world_body = world_from_body(v.planned.pose, c.pose_convention);
  if (world_body.is_proper_rotation()) {
    out.push_back({kWorldFrame, kBodyFrame, world_body.translation_m(), rotation_of(world_body.linear())});
  }
  // The original mounting maps the camera's axes with a reflection: no rotation can say it, so the viewers get
  // the cloud and the scene in the world frame and no camera frame.
  const T_body_camera body_camera = body_from_camera(c.mounting);
  if (body_camera.is_proper_rotation()) {
    out.push_back({kBodyFrame, kCameraFrame, body_camera.translation_m(), rotation_of(body_camera.linear())});
  }
  return out;
}

PointCloud in_world(PointCloud cloud, const T_world_camera& world_camera) {
  for (Eigen::Vector3d& p : cloud.points_m) p = (world_camera * Position<CameraFrame>{p}).metres;
  return cloud;
}

}  // namespace

LiveView::LiveView(LiveViewConfig config)
    : config_(std::move(config)),
      server_(with_page(config_.server), view_channels()),
      thread_([this] { show_frames(); }) {}

LiveView::~LiveView() {
  stop_ = true;
  thread_.join();
}

bool LiveView::watched() const {
  for (ChannelId c = 0; c < kChannels; ++c) {
    if (server_.has_subscribers(c)) return true;
  }
  return false;
}

void LiveView::offer(ViewedFrame frame) { newest_.put(std::move(frame)); }

void LiveView::note_reply(const Reply& reply) {
  std::lock_guard lock(reply_mutex_);
  last_reply_ = reply;
}

std::uint16_t LiveView::port() const { return server_.port(); }

FoxgloveServerCounters LiveView::counters() const { return server_.counters(); }

void LiveView::show_frames() {
  while (!stop_) {
    if (auto v = newest_.take(std::chrono::milliseconds(100))) {
      try {
        show(*v);
      } catch (const std::exception&) {
        // A frame the view cannot draw (an image of another size) is skipped; planning is untouched.
      }
    }
  }
}

void LiveView::show(const ViewedFrame& v) {
  const std::int64_t stamp = v.frame.times.capture_ns;
  const auto when = static_cast<std::uint64_t>(stamp);
  const auto wanted = [&](Channel c) { return server_.has_subscribers(c); };
  const T_world_camera world_camera = world_from_camera(v.planned.pose, config_.mounting, config_.pose_convention);
  if (wanted(color) && !v.frame.color_bgr.empty()) {
    const std::vector<std::uint8_t> jpeg = v.color_jpeg.empty() ? encode_jpeg_bgr(v.frame.color_bgr, 90) : v.color_jpeg;
    server_.publish(color, when, as_text(compressed_image_message(stamp, kCameraFrame, jpeg, "jpeg")));
  }
  if (wanted(depth) && !v.frame.depth.empty()) {
    server_.publish(depth, when, as_text(depth_image_message(stamp, kCameraFrame, v.frame.depth)));
  }
  if (wanted(overlay) && v.perception) {
    const FramePerception& p = *v.perception;
    const cv::Mat mask = p.target_instance() ? p.target_instance()->mask : cv::Mat();
    const cv::Mat drawn = draw_overlay(v.frame.color_bgr, v.frame.depth,
                                       mask.empty() ? cv::Mat::zeros(v.frame.depth.size(), CV_8UC1) : mask, p.plan,
                                       v.frame.intrinsics, p.instances);
    server_.publish(overlay, when,
                    as_text(compressed_image_message(stamp, kCameraFrame,
                                                     encode_jpeg_bgr(drawn, config_.overlay_jpeg_quality), "jpeg")));
  }
  if (wanted(cloud) && v.perception && v.planned.target_world) {
    const PointCloud world = in_world(annotated_cloud(v.perception->plan), world_camera);
    server_.publish(cloud, when, as_text(point_cloud_message(stamp, kWorldFrame, world)));
  }
  if (wanted(scene)) server_.publish(scene, when, as_text(scene_update_message(stamp, scene_of(v, world_camera))));
  if (wanted(transforms)) {
    server_.publish(transforms, when, as_text(frame_transforms_message(stamp, transforms_of(v, config_))));
  }
  if (wanted(target) && v.planned.target_world) {
    const Eigen::Quaterniond yaw(Eigen::AngleAxisd(v.planned.yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
    server_.publish(target, when, as_text(pose_message(stamp, kWorldFrame, v.planned.target_world->metres, yaw)));
  }
  if (wanted(status)) server_.publish(status, when, status_json(v).dump());
}

nlohmann::json LiveView::status_json(const ViewedFrame& v) const {
  const VisionCounters& c = v.counters;
  const FoxgloveServerCounters view = server_.counters();
  nlohmann::json j{
      {"plan", plan_json(v.planned)},
      {"frame_age_ms", static_cast<double>(v.planned.timeline.planned_ns - v.frame.times.capture_ns) / 1e6},
      {"counts",
       {{"frames_received", c.frames_received},
        {"frames_refused", c.frames_refused},
        {"frames_stale", c.frames_stale},
        {"frames_planned", c.frames_planned},
        {"poses", c.poses},
        {"targets", c.targets},
        {"repeats", c.repeats},
        {"nothings", c.nothings}}},
      {"view",
       {{"viewers", view.viewers_now},
        {"messages_sent", view.messages_sent},
        {"messages_dropped", view.messages_dropped}}}};
  std::lock_guard lock(reply_mutex_);
  if (last_reply_) j["last_reply"] = reply_json(*last_reply_);
  return j;
}

}  // namespace swoop
