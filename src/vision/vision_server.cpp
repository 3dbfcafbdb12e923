#include "vision/vision_server.h"

#include <condition_variable>
#include <fstream>
#include <iomanip>
#include <mutex>
#include <optional>
#include <ostream>
#include <sstream>
#include <thread>

#include "core/error.h"

namespace swoop {

namespace {

enum class ReplyKind { target, repeat, nothing, closing };
const char* to_string(ReplyKind kind) {
  static constexpr std::array<const char*, 4> names{"target", "repeat", "nothing", "closing"};
  return names[static_cast<std::size_t>(kind)];
}

struct Reply {
  ReplyKind kind = ReplyKind::nothing;
  std::string reason;
  std::uint64_t frame_sequence = 0;
  std::int64_t frame_captured_ns = 0;  // of the frame the target rests on
  std::optional<Position<WorldFrame>> raw, sent;
  double yaw_deg = 0.0;
  std::string label;
  float confidence = 0.0f;
};

std::string milliseconds(double seconds) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(0) << seconds * 1000.0;
  return text.str();
}

std::string encode(const Reply& r) {
  if (r.kind == ReplyKind::closing) return encode_closing();
  if (!r.sent) return encode_nothing();
  return encode_target(*r.sent, r.yaw_deg, r.label, r.confidence);
}

// One CSV row per reply: what was answered, from which frame and pose, and why.
class ReplyLog {
 public:
  explicit ReplyLog(const std::string& path) {
    if (path.empty()) return;
    out_.open(path);
    if (!out_) throw Error(ErrorCode::unreadable_file, path + ": cannot write");
    out_ << "replied_ns,kind,frame_sequence,frame_captured_ns,pose_x_m,pose_y_m,pose_z_m,pose_roll_rad,pose_pitch_rad,pose_yaw_rad,"
            "raw_x_m,raw_y_m,raw_z_m,sent_x_m,sent_y_m,sent_z_m,yaw_deg,label,confidence,reason\n";
  }
  void add(const Reply& r, const DronePose& pose, std::int64_t replied_ns) {
    if (!out_.is_open()) return;
    out_ << replied_ns << "," << to_string(r.kind) << "," << r.frame_sequence << "," << r.frame_captured_ns
         << std::setprecision(9);
    for (int i = 0; i < 3; ++i) out_ << "," << pose.position_m[i];
    out_ << "," << pose.attitude.roll_rad << "," << pose.attitude.pitch_rad << "," << pose.attitude.yaw_rad;
    put(r.raw);
    put(r.sent);
    out_ << "," << r.yaw_deg << "," << r.label << "," << r.confidence << ",\"" << r.reason << "\"\n";
    out_.flush();
  }

 private:
  void put(const std::optional<Position<WorldFrame>>& p) {
    for (int i = 0; i < 3; ++i) {
      out_ << ",";
      if (p) out_ << p->metres[i];
    }
  }
  std::ofstream out_;
};

// The latest received frame; a newer one replaces it unread.
class FrameSlot {
 public:
  void put(ReceivedFrame frame, VisionCounters& counters) {
    const std::lock_guard lock(mutex_);
    if (latest_) ++counters.frames_overwritten;
    ++counters.frames_received;
    latest_ = std::move(frame);
  }
  std::optional<ReceivedFrame> take() {
    const std::lock_guard lock(mutex_);
    std::optional<ReceivedFrame> out = std::move(latest_);
    latest_.reset();
    return out;
  }
  std::mutex& mutex() { return mutex_; }

 private:
  std::mutex mutex_;
  std::optional<ReceivedFrame> latest_;
};

// What the last usable frame said, for repeats while it is still young.
struct LastTarget {
  std::int64_t captured_ns = 0;
  std::uint64_t sequence = 0;
  double yaw_deg = 0.0;
  std::string label;
  float confidence = 0.0f;
};

}  // namespace

struct VisionServer::State {
  VisionServerConfig config;
  std::ostream& log;
  std::unique_ptr<FrameReceiver> receiver;
  BridgeServer bridge;
  Perception perception;
  TargetSmoother smoother;
  LatencyLog latency;
  ReplyLog replies;
  FrameSlot slot;
  mutable std::mutex counters_mutex;
  VisionCounters counters;
  std::optional<LastTarget> last;
  std::int64_t last_summary_ns = 0;

  State(const VisionServerConfig& c, std::ostream& l)
      : config(c), log(l), receiver(make_frame_receiver(c.frames, c.imagezmq_intrinsics)),
        bridge(c.bridge_endpoint), perception(c.perception), smoother(c.smoothing), latency(c.latency_csv),
        replies(c.reply_csv) {}

  void count(const std::function<void(VisionCounters&)>& change) {
    const std::lock_guard lock(counters_mutex);
    change(counters);
  }

  void receive_frames(const std::atomic<bool>& stop) {
    while (!stop) {
      try {
        if (auto frame = receiver->receive(config.poll)) {
          const std::lock_guard lock(counters_mutex);
          slot.put(std::move(*frame), counters);
        }
      } catch (const Error& e) {
        count([](VisionCounters& c) { ++c.frames_refused; });
        log << "vision: refused a frame (" << swoop::to_string(e.code()) << "): " << e.what() << std::endl;
      }
    }
  }

  double age_s(const ReceivedFrame& f, std::int64_t now) const {
    const std::int64_t from = config.age_from_receipt ? f.received_ns : f.frame.times.capture_ns;
    return static_cast<double>(now - from) * 1e-9;
  }

  Reply plan_on(const ReceivedFrame& f, const PoseRequest& pose, FrameTimeline& timeline) {
    Reply r;
    r.frame_sequence = f.frame.sequence;
    r.frame_captured_ns = f.frame.times.capture_ns;
    timeline.picked_ns = now_ns();
    FramePerception p = perception.run(f.frame.color_bgr, f.frame.depth, f.frame.intrinsics, pose.pose);
    timeline.segmented_ns = timeline.picked_ns + static_cast<std::int64_t>(p.segment_ms * 1e6);
    timeline.planned_ns = now_ns();
    if (!p.usable()) {
      r.reason = p.reason;
      return r;
    }
    const Instance& target = *p.target_instance();
    r.raw = p.plan.target_world;
    smoother.add({p.plan.target_world, f.frame.times.capture_ns});
    r.sent = smoother.current(now_ns());
    r.kind = ReplyKind::target;
    last = LastTarget{f.frame.times.capture_ns, f.frame.sequence, p.plan.grasp_yaw_deg, target.class_name,
                      target.score};
    r.yaw_deg = last->yaw_deg;
    r.label = last->label;
    r.confidence = last->confidence;
    return r;
  }

  // No new frame: the smoothed target again while the frame behind it is young enough, else Nothing.
  Reply repeat_or_nothing(std::int64_t now) {
    Reply r;
    const double max_age_ns = config.max_frame_age_s * 1e9;
    if (!last || static_cast<double>(now - last->captured_ns) > max_age_ns) {
      r.reason = "no frame younger than " + milliseconds(config.max_frame_age_s) + " ms";
      return r;
    }
    r.sent = smoother.current(now);
    if (!r.sent) {
      r.reason = "no recent estimate";
      return r;
    }
    r.kind = ReplyKind::repeat;
    r.frame_sequence = last->sequence;
    r.frame_captured_ns = last->captured_ns;
    r.yaw_deg = last->yaw_deg;
    r.label = last->label;
    r.confidence = last->confidence;
    return r;
  }

  Reply answer(const PoseRequest& pose, std::optional<FrameTimeline>& timeline) {
    std::optional<ReceivedFrame> frame = slot.take();
    const std::int64_t now = now_ns();
    if (!frame) return repeat_or_nothing(now);
    if (age_s(*frame, now) > config.max_frame_age_s) {
      count([](VisionCounters& c) { ++c.frames_stale; });
      Reply r;
      r.frame_sequence = frame->frame.sequence;
      r.reason = "stale frame: " + milliseconds(age_s(*frame, now)) + " ms old";
      return r;
    }
    timeline = FrameTimeline{frame->frame.sequence, frame->frame.times.capture_ns, frame->frame.times.send_ns,
                             frame->received_ns, frame->decoded_ns};
    return plan_on(*frame, pose, *timeline);
  }

  void send(const Reply& r, const DronePose& pose) {
    bridge.reply(encode(r));
    replies.add(r, pose, now_ns());
    count([&](VisionCounters& c) {
      if (r.kind == ReplyKind::target) ++c.targets;
      if (r.kind == ReplyKind::repeat) ++c.repeats;
      if (r.kind == ReplyKind::nothing) ++c.nothings;
      if (r.kind == ReplyKind::closing) c.closing_sent = true;
    });
  }

  void serve_pose(const PoseRequest& pose) {
    count([](VisionCounters& c) { ++c.poses; });
    std::optional<FrameTimeline> timeline;
    const Reply r = answer(pose, timeline);
    send(r, pose.pose);
    if (timeline) {
      timeline->replied_ns = now_ns();
      latency.add(*timeline);
    }
    if (config.print_frames || (r.kind == ReplyKind::nothing && !r.reason.empty())) print(r);
  }

  void print(const Reply& r) const {
    log << "vision: frame " << r.frame_sequence << " " << to_string(r.kind);
    if (r.sent) {
      log << std::fixed << std::setprecision(3) << " world (" << r.sent->metres.x() << ", " << r.sent->metres.y()
          << ", " << r.sent->metres.z() << ") m, yaw " << std::setprecision(1) << r.yaw_deg << " deg, " << r.label;
    }
    if (!r.reason.empty()) log << " (" << r.reason << ")";
    log << std::endl;
  }

  void maybe_summarise() {
    if (config.summary_every_s <= 0.0 || latency.size() == 0) return;
    const std::int64_t now = now_ns();
    if (static_cast<double>(now - last_summary_ns) < config.summary_every_s * 1e9) return;
    last_summary_ns = now;
    log << "vision: " << latency.summary_text() << std::flush;
  }

  void serve_bridge(const std::atomic<bool>& stop) {
    last_summary_ns = now_ns();
    while (!stop) {
      try {
        if (auto pose = bridge.wait_for_pose(config.poll)) serve_pose(*pose);
      } catch (const Error& e) {
        count([](VisionCounters& c) { ++c.poses_refused; });
        log << "vision: refused a bridge request (" << swoop::to_string(e.code()) << "): " << e.what() << std::endl;
      }
      maybe_summarise();
    }
  }

  void send_closing() {
    const auto deadline = std::chrono::steady_clock::now() + config.closing_wait;
    while (std::chrono::steady_clock::now() < deadline) {
      try {
        if (auto pose = bridge.wait_for_pose(config.poll)) {
          Reply r;
          r.kind = ReplyKind::closing;
          send(r, pose->pose);
          log << "vision: sent closing to the bridge" << std::endl;
          return;
        }
      } catch (const Error&) {
        continue;  // answered "Nothing" already; wait for a proper request
      }
    }
    log << "vision: the bridge did not ask within " << config.closing_wait.count() << " ms; no closing sent"
        << std::endl;
  }
};

VisionServer::VisionServer(const VisionServerConfig& config, std::ostream& log)
    : state_(std::make_unique<State>(config, log)) {}

VisionServer::~VisionServer() = default;

void VisionServer::run(const std::atomic<bool>& stop) {
  std::atomic<bool> stop_receiving = false;
  std::thread receiver([&] { state_->receive_frames(stop_receiving); });
  state_->serve_bridge(stop);
  state_->send_closing();
  stop_receiving = true;
  receiver.join();
  state_->log << "vision: " << state_->latency.summary_text() << std::flush;
}

VisionCounters VisionServer::counters() const {
  const std::lock_guard lock(state_->counters_mutex);
  return state_->counters;
}

const LatencyLog& VisionServer::latency() const { return state_->latency; }

std::string VisionServer::frame_endpoint() const { return state_->receiver->endpoint(); }

}  // namespace swoop
