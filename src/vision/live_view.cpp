#include "vision/live_view.h"

#include <algorithm>

#include "codec/jpeg_codec.h"
#include "core/base64.h"
#include "foxglove/foxglove_messages.h"
#include "geometry/euler.h"
#include "recording/frame_mcap.h"
#include "vision/plan_json.h"
#include "vision/view_messages.h"
#include "vision/view_page.h"

namespace swoop {

namespace {

// The view's messages first, so that a ViewChannel is its channel's id.
enum Channel : ChannelId {
  overlay,
  annotations,
  cloud,
  scene,
  transforms,
  color,
  depth,
  target,
  status,
  estimate,
  calibration,
  kChannels
};
static_assert(static_cast<ChannelId>(ViewChannel::transforms) == transforms);

constexpr char kStatusJsonSchema[] = R"({"title": "swoop.Status", "type": "object", "properties": {
  "plan": {"type": "object"}, "frame_age_ms": {"type": "number"}, "counts": {"type": "object"},
  "last_reply": {"type": "object"}, "view": {"type": "object"}}})";

FoxgloveChannel protobuf_channel(const char* topic, FoxgloveType type) {
  const MessageSchema schema = schema_of(type);
  return {topic, "protobuf", schema.name, base64(schema.descriptor_set), "protobuf"};
}

std::vector<FoxgloveChannel> view_channels() {
  std::vector<FoxgloveChannel> c(kChannels);
  c[color] = protobuf_channel(kColorTopic, FoxgloveType::compressed_image);
  c[depth] = protobuf_channel(kDepthTopic, FoxgloveType::raw_image);
  for (ViewChannel v : kViewChannels) c[static_cast<ChannelId>(v)] = protobuf_channel(topic_of(v), type_of(v));
  c[target] = protobuf_channel(kTargetTopic, FoxgloveType::pose_in_frame);
  c[estimate] = protobuf_channel(kEstimateTopic, FoxgloveType::pose_in_frame);
  c[calibration] = protobuf_channel(kCalibrationTopic, FoxgloveType::camera_calibration);
  c[status] = {kStatusTopic, "json", "swoop.Status", kStatusJsonSchema, "jsonschema"};
  return c;
}

FoxgloveServerConfig with_page(FoxgloveServerConfig config) {
  if (config.page_html.empty()) config.page_html = kViewPageHtml;
  return config;
}

}  // namespace

LiveView::LiveView(LiveViewConfig config)
    : config_(std::move(config)), server_(with_page(config_.server), view_channels()) {}

LiveView::~LiveView() { worker_.stop(); }  // its work uses the server and the settings

bool LiveView::wants_outcomes() const {
  for (ChannelId c = 0; c < kChannels; ++c) {
    if (server_.has_subscribers(c)) return true;
  }
  return false;
}

void LiveView::offer(const PlanOutcome& outcome) { worker_.offer(outcome); }

void LiveView::finish(ServerLog& log) {
  const FoxgloveServerCounters c = counters();
  log.say("vision: view: ", c.viewers_connected, " viewer(s), ", c.messages_sent, " messages sent, ",
          c.messages_dropped, " dropped for slow viewers, ", c.connections_refused, " connection(s) refused, ",
          c.requests_refused, " request(s) refused, ", c.pages_served, " page(s) served, ", frames_not_shown(),
          " frame(s) it could not show\n");
}

// The target as the bridge got it, stamped with its frame's capture; publish() only hands it over.
void LiveView::note_reply(const Reply& reply) {
  {
    std::lock_guard lock(reply_mutex_);
    last_reply_ = reply;
  }
  if (!carries_target(reply) || !server_.has_subscribers(target)) return;
  server_.publish(target, static_cast<std::uint64_t>(reply.frame_reference_ns),
                  pose_message(reply.frame_reference_ns, kWorldFrameId, reply.sent->metres,
                               yaw_rotation(degrees_to_radians(reply.yaw_deg))));
}

std::uint16_t LiveView::port() const { return server_.port(); }

FoxgloveServerCounters LiveView::counters() const { return server_.counters(); }

void LiveView::show(const PlanOutcome& v) {
  const std::int64_t stamp = v.frame.times.capture_ns;
  const auto when = static_cast<std::uint64_t>(stamp);
  const auto wanted = [&](Channel c) { return server_.has_subscribers(c); };
  if (wanted(color) && !v.frame.color_bgr.empty()) {
    const bool native = v.payloads && !v.payloads->header.empty();  // imagezmq's colour may be PNG or raw
    const std::vector<std::uint8_t> jpeg = native ? v.payloads->color : encode_jpeg_bgr(v.frame.color_bgr, 90);
    server_.publish(color, when, compressed_image_message(stamp, kCameraFrameId, jpeg, "jpeg"));
  }
  if (wanted(calibration)) {
    server_.publish(calibration, when, camera_calibration_message(stamp, kCameraFrameId, v.frame.intrinsics));
  }
  if (wanted(depth) && !v.frame.depth.empty()) {
    server_.publish(depth, when, depth_image_message(stamp, kCameraFrameId, v.frame.depth));
  }
  FrameView view(v.frame, v.planned, v.perception, config_.view);
  for (ViewChannel c : kViewChannels) {
    const auto channel = static_cast<Channel>(c);
    if (!wanted(channel)) continue;
    if (auto m = view.message(c)) server_.publish(channel, when, std::move(*m));
  }
  if (wanted(estimate) && v.planned.target_world) {
    server_.publish(estimate, when,
                    pose_message(stamp, kWorldFrameId, v.planned.target_world->metres,
                                 yaw_rotation(degrees_to_radians(v.planned.yaw_deg))));
  }
  if (wanted(status)) {
    const std::string json = status_json(v).dump();
    server_.publish(status, when, {json.begin(), json.end()});
  }
}

nlohmann::json LiveView::status_json(const PlanOutcome& v) const {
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
