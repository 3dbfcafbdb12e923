#include "vision/vision_server.h"

#include <sstream>
#include <thread>

#include "core/error.h"
#include "core/latest_slot.h"
#include "ros2/pose_topic.h"
#include "vision/bridge_responder.h"
#include "vision/frame_intake.h"
#include "vision/frame_planner.h"
#include "vision/reply_log.h"
#include "vision/server_log.h"
#include "vision/shared_poses.h"

namespace swoop {

namespace {

std::unique_ptr<FrameReceiver> open_receiver(const VisionServerConfig& c) {
  const VisionInputs& in = c.inputs;
  if (in.ros2_camera.camera.empty()) {
    FrameLinkConfig link = in.frames;
    link.keep_payloads = link.keep_payloads || observers_keep_payloads(c.outputs.observers);
    return make_frame_receiver(link, in.imagezmq_intrinsics);
  }
  ros2::RealsenseReceiverConfig r;
  r.node.domain_id = in.ros2_domain;
  r.node.name = "swoop_vision_frames";
  r.topics = in.ros2_camera;
  return ros2::make_realsense_receiver(r);
}

std::function<std::vector<std::string>()> refusals_of(const LinkSecurity& security) {
  return [&security] {
    const auto* server = std::get_if<CurveServer>(&security);
    return server && server->clients ? server->clients->take_refusals() : std::vector<std::string>{};
  };
}

}  // namespace

struct VisionServer::State {
  VisionServerConfig config;
  ServerLog log;
  std::unique_ptr<FrameReceiver> receiver;
  BridgeServer bridge;
  Perception perception;
  SharedPoses poses;
  LatencyLog latency;
  ReplyLog replies;
  LatestSlot<ReceivedFrame> frames;
  LatestSlot<PlannedFrame> plans;
  std::vector<std::unique_ptr<PlanObserver>> observers;
  FrameIntake intake;
  FramePlanner planner;
  BridgeResponder responder;
  std::unique_ptr<ros2::PoseTopic> pose_topic;  // after what it feeds
  std::int64_t last_summary_steady_ns = 0;

  State(const VisionServerConfig& c, std::ostream& out)
      : config(c),
        log(out),
        receiver(open_receiver(c)),
        bridge(c.inputs.bridge_endpoint, c.inputs.bridge_security),
        perception(c.perception),
        poses(c.serving.max_pose_gap_s, c.serving.pose_at_capture),
        latency(c.outputs.latency_csv),
        replies(c.outputs.reply_csv),
        observers(open_observers(c.outputs.observers, log)),
        intake(*receiver, c.serving, refusals_of(config.inputs.frames.security), frames, log),
        planner(perception, poses, c.serving, frames, plans, observers, log),
        responder(c.serving, poses, plans, latency, replies, observers, log, c.outputs.print_frames,
                  [this](const std::string& detection) { bridge.reply(detection); }),
        pose_topic(open_pose_topic()) {
    announce_plain_text("frame", receiver->endpoint(), c.inputs.frames.security,
                        "anyone who reaches it can send frames, and so choose the targets");
    announce_plain_text("bridge", c.inputs.bridge_endpoint, c.inputs.bridge_security,
                        "anyone who reaches it can send poses and read the targets, or answer the bridge in our place");
  }

  std::unique_ptr<ros2::PoseTopic> open_pose_topic() {
    const VisionInputs& in = config.inputs;
    if (in.ros2_pose_topic.empty()) return nullptr;
    ros2::DdsNodeConfig n;
    n.domain_id = in.ros2_domain;
    n.name = "swoop_vision_pose";
    auto topic = std::make_unique<ros2::PoseTopic>(
        n, in.ros2_pose_topic, config.perception.planner.pose_convention,
        [this](const DronePose& pose, std::int64_t steady) {
          log.guarded("pose topic", [&] { add_pose(pose, steady); });
        },
        [this](const std::string&) { log.count([](VisionCounters& c) { ++c.poses, ++c.poses_refused; }); });
    log.say("vision: drone poses from the ROS 2 topic ", in.ros2_pose_topic, " (DDS domain ", in.ros2_domain, ")\n");
    return topic;
  }

  void add_pose(const DronePose& pose, std::int64_t steady) {
    log.count([](VisionCounters& c) { ++c.poses; });
    if (config.serving.workspace.refuses(pose)) {
      log.count([](VisionCounters& c) { ++c.poses_refused; });
      return;
    }
    poses.add(pose, steady);
  }

  void announce_plain_text(const char* link, const std::string& endpoint, const LinkSecurity& security,
                           const char* risk) {
    const std::string warning = plain_text_warning(link, endpoint, security, risk);
    if (!warning.empty()) log.say("vision: ", warning, "\n");
  }

  void receive_frames(const std::atomic<bool>& stop) {
    last_summary_steady_ns = steady_ns();
    while (!stop) {
      log.guarded("receiver", [&] {
        maybe_summarise();  // here, not on the reply thread
        intake.step(config.poll);
      });
    }
  }

  void plan_frames(const std::atomic<bool>& stop) {
    while (!stop) log.guarded("planner", [&] { planner.step(config.poll); });
  }

  void serve_bridge(const std::atomic<bool>& stop) {
    while (!stop) log.guarded("bridge", [&] { serve_next_pose(); });
  }

  void serve_next_pose() {
    const std::string& endpoint = config.inputs.bridge_endpoint;
    log.note_link_events("bridge", endpoint, bridge.take_link_resets(), &VisionCounters::bridge_link_resets);
    log.note_link_events("bridge", endpoint, refusals_of(config.inputs.bridge_security)(),
                         &VisionCounters::clients_refused);
    try {
      if (auto pose = bridge.wait_for_pose(config.poll)) responder.serve(*pose);
    } catch (const Error& e) {
      log.count([](VisionCounters& c) { ++c.poses_refused; });
      log.say("vision: refused a bridge request (", kErrorCodeNames.name(e.code()), "): ", e.what(), "\n");
    }
  }

  void send_closing() {
    const auto deadline = std::chrono::steady_clock::now() + config.closing_wait;
    while (std::chrono::steady_clock::now() < deadline) {
      try {
        if (auto request = bridge.wait_for_pose(config.poll)) return responder.close(*request);
      } catch (const std::exception&) {
        continue;  // a refused request was answered "Nothing" already; wait for a proper one
      }
    }
    log.say("vision: the bridge did not ask within ", config.closing_wait.count(), " ms; no closing sent\n");
  }

  void maybe_summarise() {
    if (config.outputs.summary_every_s <= 0.0 || latency.size() == 0) return;
    const std::int64_t now = steady_ns();
    if (static_cast<double>(now - last_summary_steady_ns) < config.outputs.summary_every_s * 1e9) return;
    last_summary_steady_ns = now;
    log.say(summary_text());
  }

  std::string summary_text() const {
    const VisionCounters c = log.counters();
    std::ostringstream text;
    text << "vision: " << latency.summary_text() << "  links (reopened or connections dropped): bridge "
         << c.bridge_link_resets << ", frames " << c.frame_link_resets << "; CURVE clients refused "
         << c.clients_refused << "; refused " << c.poses_refused << " request(s), " << c.frames_refused << " frame(s), "
         << c.frames_from_future << " stamped ahead; unexpected errors " << c.unexpected_errors << "\n";
    if (const std::string tally = receiver->tally(); !tally.empty()) text << "  " << tally << "\n";
    return text.str();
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
  for (const auto& o : state_->observers) o->finish(state_->log);
  state_->log.say(state_->summary_text());
}

VisionCounters VisionServer::counters() const { return state_->log.counters(); }

const LatencyLog& VisionServer::latency() const { return state_->latency; }

std::string VisionServer::frame_endpoint() const { return state_->receiver->endpoint(); }

std::string VisionServer::engine_summary() const { return state_->perception.engine_summary(); }

}  // namespace swoop
