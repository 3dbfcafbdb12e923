#include "vision/vision_server.h"

#include <condition_variable>
#include <iomanip>
#include <mutex>
#include <optional>
#include <ostream>
#include <sstream>
#include <thread>

#include "core/error.h"
#include "core/latest_slot.h"
#include "core/shared_log.h"
#include "vision/live_view.h"
#include "vision/pose_history.h"
#include "vision/reply_log.h"
#include "vision/reply_policy.h"
#include "vision/ros2_outputs.h"
#include "vision/run_recorder.h"

namespace swoop {

namespace {

// The bridge thread adds poses, the planner reads them.
class SharedPoses {
 public:
  SharedPoses(double tolerance_s, PoseAtCapture mode)
      : history_(tolerance_s, PoseHistory::kDefaultKeep_s, mode),
        tolerance_(mode == PoseAtCapture::extrapolate
                       ? Milliseconds(0)
                       : std::chrono::duration_cast<Milliseconds>(std::chrono::duration<double>(tolerance_s))) {}
  void add(const DronePose& pose, std::int64_t time_ns) {
    const std::lock_guard lock(mutex_);
    history_.add(pose, time_ns);
    newest_ns_ = time_ns;  // the newest to arrive
    arrived_.notify_all();
  }
  // The pose at `time_ns`; to interpolate, waiting up to the tolerance for a pose after it.
  std::optional<DronePose> at(std::int64_t time_ns) {
    std::unique_lock lock(mutex_);
    arrived_.wait_for(lock, tolerance_, [&] { return newest_ns_ >= time_ns; });
    return history_.at(time_ns);
  }

 private:
  std::mutex mutex_;
  std::condition_variable arrived_;
  PoseHistory history_;
  Milliseconds tolerance_;
  std::int64_t newest_ns_ = 0;
};

// The latency log compares stamps from both machines: wall clock.
FrameTimeline timeline_of(const ReceivedFrame& f) {
  return {f.frame.sequence, f.frame.times.capture_ns, f.frame.times.send_ns, f.received.wall_ns, f.decoded_ns};
}

FrameLinkConfig keeping_payloads(FrameLinkConfig link, bool keep) {
  link.keep_payloads = link.keep_payloads || keep;
  return link;
}

}  // namespace

struct VisionServer::State {
  VisionServerConfig config;
  mutable SharedLog log;
  std::unique_ptr<FrameReceiver> receiver;
  BridgeServer bridge;
  Perception perception;
  Freshness freshness;
  ReplyPolicy policy;
  SharedPoses poses;
  LatencyLog latency;
  ReplyLog replies;
  LatestSlot<ReceivedFrame> frames;
  LatestSlot<PlannedFrame> plans;
  std::unique_ptr<RunRecorder> recorder;
  std::unique_ptr<LiveView> view;
  std::unique_ptr<Ros2Outputs> ros2;
  std::unique_ptr<ros2::DdsNode> pose_topic;
  mutable std::mutex counters_mutex;
  VisionCounters counters;
  std::int64_t last_summary_steady_ns = 0;
  static constexpr std::chrono::seconds kRepeatLineEvery{5};
  struct {
    std::string kind;
    std::chrono::steady_clock::time_point said_at;
    std::uint64_t unsaid = 0;
  } quiet_;  // the bridge thread's

  State(const VisionServerConfig& c, std::ostream& l)
      : config(c),
        log(l),
        receiver(open_receiver(c)),
        bridge(c.bridge_endpoint, c.bridge_security),
        perception(c.perception),
        freshness{c.serving.max_frame_age_s, c.serving.max_capture_lead_s},
        policy(freshness, c.serving.workspace, c.serving.smoothing),
        poses(c.serving.max_pose_gap_s, c.serving.pose_at_capture),
        latency(c.latency_csv),
        replies(c.reply_csv),
        recorder(c.record_mcap.empty() ? nullptr : std::make_unique<RunRecorder>(c.record_mcap, view_settings())),
        view(open_view()),
        ros2(open_ros2()),
        pose_topic(open_pose_topic()) {
    announce_plain_text("frame", receiver->endpoint(), c.frames.security,
                        "anyone who reaches it can send frames, and so choose the targets");
    announce_plain_text("bridge", c.bridge_endpoint, c.bridge_security,
                        "anyone who reaches it can send poses and read the targets, or answer the bridge in our place");
  }

  ViewSettings view_settings() const {
    return {config.perception.planner.mounting, config.perception.planner.pose_convention};
  }

  static std::unique_ptr<FrameReceiver> open_receiver(const VisionServerConfig& c) {
    if (c.ros2_camera.camera.empty()) {
      return make_frame_receiver(keeping_payloads(c.frames, !c.record_mcap.empty() || !c.view_endpoint.empty()),
                                 c.imagezmq_intrinsics);
    }
    ros2::RealsenseReceiverConfig r;
    r.node.domain_id = c.ros2_domain;
    r.node.name = "swoop_vision_frames";
    r.topics = c.ros2_camera;
    return ros2::make_realsense_receiver(r);
  }

  // Best effort: it matches reliable and best-effort publishers alike (PX4's bridges, mocap nodes).
  std::unique_ptr<ros2::DdsNode> open_pose_topic() {
    if (config.ros2_pose_topic.empty()) return nullptr;
    ros2::DdsNodeConfig n;
    n.domain_id = config.ros2_domain;
    n.name = "swoop_vision_pose";
    auto node = std::make_unique<ros2::DdsNode>(n);
    node->subscribe(config.ros2_pose_topic, ros2::kPoseStampedType, ros2::kSensorDataQos,
                    [this](ros2::CdrBytes m) { guarded("pose topic", [&] { add_topic_pose(m); }); });
    log.say("vision: drone poses from the ROS 2 topic ", config.ros2_pose_topic, " (DDS domain ", config.ros2_domain,
            ")\n");
    return node;
  }

  // Placed on the steady clock by its stamp, as a frame's capture is.
  void add_topic_pose(const ros2::CdrBytes& message) {
    const Instant received = Instant::now();
    count([](VisionCounters& c) { ++c.poses; });
    try {
      const ros2::PoseStamped p = ros2::decode_pose_stamped(message);
      const DronePose pose = drone_pose_of(p.pose.position_m, p.pose.orientation.normalized().toRotationMatrix(),
                                           config.perception.planner.pose_convention);
      if (config.serving.workspace.refuses(pose)) {
        count([](VisionCounters& c) { ++c.poses_refused; });
        return;
      }
      poses.add(pose, received.steady_of(p.header.stamp_ns));
    } catch (const Error&) {
      count([](VisionCounters& c) { ++c.poses_refused; });
    }
  }

  std::unique_ptr<Ros2Outputs> open_ros2() {
    if (!config.ros2) return nullptr;
    Ros2OutputsConfig r;
    r.node.domain_id = config.ros2_domain;
    r.node.name = "swoop_vision";
    r.view = view_settings();
    auto opened = std::make_unique<Ros2Outputs>(std::move(r));
    log.say("vision: ROS 2 topics /swoop/target, /swoop/detections, /swoop/object_cloud and /tf on DDS domain ",
            config.ros2_domain, " (Fast DDS)\n");
    return opened;
  }

  std::unique_ptr<LiveView> open_view() {
    if (config.view_endpoint.empty()) return nullptr;
    LiveViewConfig v;
    v.server.endpoint = config.view_endpoint;
    v.server.name = "swoop vision";
    v.server.log = [this](const std::string& line) { log.say(line, "\n"); };
    v.view = view_settings();
    auto opened = std::make_unique<LiveView>(std::move(v));
    // The port as bound: 0 in the endpoint picks a free one.
    const std::string at =
        config.view_endpoint.substr(0, config.view_endpoint.rfind(':') + 1) + std::to_string(opened->port());
    log.say("vision: live view on ws://", at, " (Foxglove WebSocket) and its page at http://", at, "/\n");
    return opened;
  }

  void announce_plain_text(const char* link, const std::string& endpoint, const LinkSecurity& security,
                           const char* risk) {
    const std::string warning = plain_text_warning(link, endpoint, security, risk);
    if (!warning.empty()) log.say("vision: ", warning, "\n");
  }

  static std::vector<std::string> refusals_of(const LinkSecurity& security) {
    const auto* server = std::get_if<CurveServer>(&security);
    return server && server->clients ? server->clients->take_refusals() : std::vector<std::string>{};
  }

  template <class Change>
  void count(Change&& change) {
    const std::lock_guard lock(counters_mutex);
    change(counters);
  }

  std::int64_t reference_wall_ns(const ReceivedFrame& f) const {
    return config.serving.age_from_receipt ? f.received.wall_ns : f.frame.times.capture_ns;
  }
  // Put on the steady clock at receipt: a step of the wall clock afterwards ages no frame and drops no pose.
  std::int64_t reference_steady_ns(const ReceivedFrame& f) const { return f.received.steady_of(reference_wall_ns(f)); }

  // Refused and counted; said for the first such frame only, since a forger sends them at its own rate.
  bool from_the_future(const ReceivedFrame& f) {
    const std::int64_t reference = reference_steady_ns(f), now = steady_ns();
    if (!freshness.stamped_ahead(reference, now)) return false;
    std::uint64_t n = 0;
    count([&](VisionCounters& c) { n = ++c.frames_from_future; });
    if (n == 1) {
      log.say("vision: refused frame ", f.frame.sequence, ": stamped ", milliseconds(-freshness.age_s(reference, now)),
              " ms ahead of this clock (more than ", milliseconds(config.serving.max_capture_lead_s),
              " ms); such frames are counted in the summary\n");
    }
    return true;
  }

  // Lost links are reopened, connections over the bounds dropped, and clients not on an allow-list refused by the
  // transport: each said and counted.
  void note_link_events(const char* link, const std::string& endpoint, const std::vector<std::string>& why,
                        std::uint64_t VisionCounters::*counter) {
    for (const std::string& w : why) {
      std::uint64_t total = 0;
      count([&](VisionCounters& c) { total = ++(c.*counter); });
      log.say("vision: ", link, " link ", endpoint, ": ", w, " (", total, " so far)\n");
    }
  }

  // The last guard of every thread: whatever escapes one step (an allocation that failed, a library's own
  // exception) is said and counted, and the thread goes on with the next step instead of ending the process.
  template <class Step>
  void guarded(const char* thread, Step&& step) {
    try {
      step();
    } catch (const std::exception& e) {
      count([](VisionCounters& c) { ++c.unexpected_errors; });
      log.say("vision: ", thread, " thread: unexpected error: ", e.what(), "; going on\n");
    }
  }

  // Thread 1: frames off the wire, decoded, into the frame slot.
  void receive_frames(const std::atomic<bool>& stop) {
    last_summary_steady_ns = steady_ns();
    while (!stop) guarded("receiver", [&] { receive_frame(); });
  }

  void receive_frame() {
    maybe_summarise();  // here, not on the reply thread
    note_link_events("frame", receiver->endpoint(), receiver->take_link_resets(), &VisionCounters::frame_link_resets);
    note_link_events("frame", receiver->endpoint(), refusals_of(config.frames.security),
                     &VisionCounters::clients_refused);
    try {
      if (auto frame = receiver->receive(config.poll)) {
        if (from_the_future(*frame)) return;
        const bool replaced = frames.put(std::move(*frame));
        count([&](VisionCounters& c) {
          ++c.frames_received;
          c.frames_overwritten += replaced;
        });
      }
    } catch (const Error& e) {
      count([](VisionCounters& c) { ++c.frames_refused; });
      log.say("vision: refused a frame (", kErrorCodeNames.name(e.code()), "): ", e.what(), "\n");
    }
  }

  // Thread 2: the newest frame segmented and planned, into the plan slot.
  void plan_frames(const std::atomic<bool>& stop) {
    while (!stop) guarded("planner", [&] { plan_newest_frame(); });
  }

  void plan_newest_frame() {
    std::optional<ReceivedFrame> frame = frames.take(config.poll);
    if (!frame) return;
    const std::int64_t reference = reference_steady_ns(*frame);
    if (freshness.too_old(reference, steady_ns())) {
      count([](VisionCounters& c) { ++c.frames_stale; });
      PlannedFrame stale;
      stale.timeline = timeline_of(*frame);
      stale.timeline.stop_at_pickup(now_ns());
      stale.reason = "frame too old when the planner took it";
      show(*frame, stale, std::nullopt);
      record(std::move(*frame), stale, std::nullopt);
      return;
    }
    auto [planned, perceived] = plan(*frame, reference);
    show(*frame, planned, perceived);
    if (ros2) ros2->offer({planned, perceived});
    record(std::move(*frame), planned, std::move(perceived));
    const bool replaced = plans.put(std::move(planned));
    count([&](VisionCounters& c) {
      ++c.frames_planned;
      c.plans_overwritten += replaced;
    });
  }

  // Nothing is copied while nobody watches.
  void show(const ReceivedFrame& f, const PlannedFrame& planned, const std::optional<FramePerception>& perceived) {
    if (!view || !view->watched()) return;
    const bool native = !f.payloads.header.empty();
    view->offer({f.frame, native ? f.payloads.color : std::vector<std::uint8_t>{}, planned, perceived, [&] {
                   const std::lock_guard lock(counters_mutex);
                   return counters;
                 }()});
  }

  void record(ReceivedFrame f, const PlannedFrame& planned, std::optional<FramePerception> perceived) {
    if (!recorder) return;
    recorder->offer({std::move(f.payloads), std::move(f.frame), f.received.wall_ns, planned, std::move(perceived)});
  }

  void close_recording() {
    if (!recorder) return;
    try {
      recorder->close();
      const std::uint64_t dropped = recorder->dropped();
      log.say("vision: recorded ", recorder->written(), " frames to ", config.record_mcap,
              dropped ? ", " + std::to_string(dropped) + " dropped (the disk fell behind)" : std::string(), "\n");
    } catch (const Error& e) {
      log.say("vision: ", e.what(), "\n");
    }
  }

  // The observers' threads say nothing while they run: their counts, at the end.
  void summarise_observers() {
    if (view) {
      const FoxgloveServerCounters c = view->counters();
      log.say("vision: view: ", c.viewers_connected, " viewer(s), ", c.messages_sent, " messages sent, ",
              c.messages_dropped, " dropped for slow viewers, ", c.connections_refused, " connection(s) refused, ",
              c.requests_refused, " request(s) refused, ", c.pages_served, " page(s) served, ",
              view->frames_not_shown(), " frame(s) it could not show\n");
    }
    if (ros2) log.say("vision: ROS 2: ", ros2->frames_not_published(), " frame(s) that could not be published\n");
  }

  // The plan, and what perception made of the frame when it ran.
  std::pair<PlannedFrame, std::optional<FramePerception>> plan(const ReceivedFrame& f, std::int64_t reference) {
    PlannedFrame p;
    p.reference_steady_ns = reference;
    p.reference_wall_ns = reference_wall_ns(f);
    p.timeline = timeline_of(f);
    const auto pose = poses.at(reference);  // to interpolate, may wait for the bridge's next pose
    p.timeline.picked_ns = now_ns();
    if (!pose) {
      p.reason = "no drone pose within " + milliseconds(config.serving.max_pose_gap_s) + " ms of the frame's capture";
      p.timeline.stop_at_pickup(p.timeline.picked_ns);
      return {p, std::nullopt};
    }
    p.pose = *pose;
    // The pose matters beyond the last transform: the round-section fit takes the vertical from it.
    FramePerception result = perception.run(f.frame.color_bgr, f.frame.depth, f.frame.intrinsics, *pose);
    p.timeline.segmented_ns = p.timeline.picked_ns + static_cast<std::int64_t>(result.segment_ms * 1e6);
    p.timeline.detect_ms = result.detection.detect_ms;
    p.timeline.detection_age_ms = result.detection.age_ms;
    p.timeline.planned_ns = now_ns();
    if (!result.usable()) {
      p.reason = result.reason;
      return {p, std::move(result)};
    }
    p.target_world = result.plan.target_world;
    p.yaw_deg = result.plan.grasp_yaw_deg;
    p.label = result.target_instance()->class_name;
    p.confidence = result.target_instance()->score;
    return {p, std::move(result)};
  }

  void send(const Reply& r) {
    bridge.reply(encode(r));
    replies.add(r, now_ns());
    if (view) view->note_reply(r);
    count([&](VisionCounters& c) {
      c.targets += r.kind == ReplyKind::target;
      c.repeats += r.kind == ReplyKind::repeat;
      c.nothings += r.kind == ReplyKind::nothing;
      c.closing_sent = c.closing_sent || r.kind == ReplyKind::closing;
    });
  }

  // Thread 3 (the caller's): every pose answered at once.
  void serve_pose(const PoseRequest& request) {
    count([](VisionCounters& c) { ++c.poses; });
    if (auto why = config.serving.workspace.refuses(request.pose)) {
      count([](VisionCounters& c) { ++c.poses_refused; });
      Reply nothing;
      nothing.pose = request.pose;
      nothing.reason = *why;
      send(nothing);  // answered, never used: not in the pose history, no plan placed with it
      say_nothing(nothing);
      return;
    }
    poses.add(request.pose, request.received.steady_ns);
    std::optional<PlannedFrame> plan = plans.take();
    const Reply r = policy.answer(plan, request.pose, steady_ns());
    send(r);
    if (plan) {
      plan->timeline.replied_ns = now_ns();
      latency.add(plan->timeline);
    }
    if (config.print_frames) {
      print(r);
    } else if (r.kind == ReplyKind::nothing && !r.reason.empty()) {
      say_nothing(r);
    }
  }

  // A reason repeated reply after reply (no frame yet; a bridge sending the same absurd pose at its own rate)
  // is said once, then counted and said again with the count every few seconds: no peer floods the log.
  void say_nothing(const Reply& r) {
    std::string kind = r.reason;  // the reason without its numbers (ages, frame numbers)
    std::erase_if(kind, [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; });
    const auto now = std::chrono::steady_clock::now();
    if (kind == quiet_.kind && now - quiet_.said_at < kRepeatLineEvery) {
      ++quiet_.unsaid;
      return;
    }
    if (quiet_.unsaid > 0) log.say("vision: ", quiet_.unsaid, " more repl(ies) like that\n");
    quiet_ = {kind, now, 0};
    print(r);
  }

  void print(const Reply& r) const {
    std::ostringstream line;
    line << "vision: frame " << r.frame_sequence << " " << kReplyKindNames.name(r.kind);
    if (r.sent) {
      line << std::fixed << std::setprecision(3) << " world (" << r.sent->metres.x() << ", " << r.sent->metres.y()
           << ", " << r.sent->metres.z() << ") m, yaw " << std::setprecision(1) << r.yaw_deg << " deg, " << r.label;
    }
    if (!r.reason.empty()) line << " (" << r.reason << ")";
    log.say(line.str(), "\n");
  }

  void maybe_summarise() {
    if (config.summary_every_s <= 0.0 || latency.size() == 0) return;
    const std::int64_t now = steady_ns();
    if (static_cast<double>(now - last_summary_steady_ns) < config.summary_every_s * 1e9) return;
    last_summary_steady_ns = now;
    log.say(summary_text());
  }

  std::string summary_text() const {
    const VisionCounters c = [&] {
      const std::lock_guard lock(counters_mutex);
      return counters;
    }();
    std::ostringstream text;
    text << "vision: " << latency.summary_text() << "  links (reopened or connections dropped): bridge "
         << c.bridge_link_resets << ", frames " << c.frame_link_resets << "; CURVE clients refused "
         << c.clients_refused << "; refused " << c.poses_refused << " request(s), " << c.frames_refused << " frame(s), "
         << c.frames_from_future << " stamped ahead; unexpected errors " << c.unexpected_errors << "\n";
    return text.str();
  }

  void serve_bridge(const std::atomic<bool>& stop) {
    while (!stop) guarded("bridge", [&] { serve_next_pose(); });
  }

  void serve_next_pose() {
    note_link_events("bridge", config.bridge_endpoint, bridge.take_link_resets(), &VisionCounters::bridge_link_resets);
    note_link_events("bridge", config.bridge_endpoint, refusals_of(config.bridge_security),
                     &VisionCounters::clients_refused);
    try {
      if (auto pose = bridge.wait_for_pose(config.poll)) serve_pose(*pose);
    } catch (const Error& e) {
      count([](VisionCounters& c) { ++c.poses_refused; });
      log.say("vision: refused a bridge request (", kErrorCodeNames.name(e.code()), "): ", e.what(), "\n");
    }
  }

  void send_closing() {
    const auto deadline = std::chrono::steady_clock::now() + config.closing_wait;
    while (std::chrono::steady_clock::now() < deadline) {
      try {
        if (auto request = bridge.wait_for_pose(config.poll)) {
          Reply r;
          r.kind = ReplyKind::closing;
          r.pose = request->pose;
          send(r);
          log.say("vision: sent closing to the bridge\n");
          return;
        }
      } catch (const std::exception&) {
        continue;  // a refused request was answered "Nothing" already; wait for a proper one
      }
    }
    log.say("vision: the bridge did not ask within ", config.closing_wait.count(), " ms; no closing sent\n");
  }
};

VisionServer::VisionServer(const VisionServerConfig& config, std::ostream& log)
    : state_(std::make_unique<State>(config, log)) {}

VisionServer::~VisionServer() = default;

void VisionServer::run(const std::atomic<bool>& stop) {
  std::atomic<bool> stop_workers = false;
  std::thread receiver([&] { state_->receive_frames(stop_workers); });
  std::thread planner([&] { state_->plan_frames(stop_workers); });
  state_->serve_bridge(stop);
  state_->send_closing();
  stop_workers = true;
  receiver.join();
  planner.join();
  state_->close_recording();
  state_->summarise_observers();
  state_->log.say(state_->summary_text());
}

VisionCounters VisionServer::counters() const {
  const std::lock_guard lock(state_->counters_mutex);
  return state_->counters;
}

const LatencyLog& VisionServer::latency() const { return state_->latency; }

std::string VisionServer::frame_endpoint() const { return state_->receiver->endpoint(); }

std::string VisionServer::engine_summary() const { return state_->perception.engine_summary(); }

}  // namespace swoop
