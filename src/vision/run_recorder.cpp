#include "vision/run_recorder.h"

#include "core/error.h"
#include "core/topic_names.h"
#include "geometry/euler.h"
#include "recording/mcap_writer.h"
#include "vision/plan_json.h"
#include "vision/ros2_plan_messages.h"

namespace swoop {

class RunRecorder::PlanChannels {
 public:
  virtual ~PlanChannels() = default;
  // Logged at the plan's end (or the receipt, if later), published at the capture, as the targets.
  virtual void write(const PlanOutcome& e, std::uint32_t sequence, std::uint64_t log_ns, std::uint64_t capture_ns) = 0;
};

// Foxglove's schemas: the frame's estimate, the plan as JSON and what the live view shows of it.
class RunRecorder::FoxglovePlanChannels : public PlanChannels {
 public:
  FoxglovePlanChannels(FrameMcapWriter& writer, const ViewSettings& view) : writer_(writer), view_(view) {
    const std::string_view schema(kPlanJsonSchema);
    plan_ = writer.mcap().add_channel(
        {writer.mcap().add_schema("swoop.Plan", "jsonschema",
                                  {reinterpret_cast<const std::uint8_t*>(schema.data()), schema.size()}),
         kPlanTopic,
         "json",
         {}});
    estimate_ = writer.add_pose_channel(kEstimateTopic);
    for (ViewChannel c : kViewChannels) {
      view_channels_[static_cast<std::size_t>(c)] =
          add_protobuf_channel(writer.mcap(), schema_of(type_of(c)), topic_of(c));
    }
  }

  void write(const PlanOutcome& e, std::uint32_t sequence, std::uint64_t log_ns, std::uint64_t capture_ns) override {
    const PlannedFrame& p = e.planned;
    if (p.target_world) {
      writer_.write_pose(estimate_, e.frame.sequence, e.frame.times.capture_ns, p.timeline.planned_ns, *p.target_world,
                         degrees_to_radians(p.yaw_deg));
    }
    const std::string json = plan_json(p).dump();
    McapWriter& mcap = writer_.mcap();
    mcap.write(plan_, sequence, log_ns, capture_ns, {reinterpret_cast<const std::uint8_t*>(json.data()), json.size()});
    FrameView view(e.frame, p, e.perception, view_);
    for (ViewChannel c : kViewChannels) {
      if (auto m = view.message(c))
        mcap.write(view_channels_[static_cast<std::size_t>(c)], sequence, log_ns, capture_ns, *m);
    }
  }

 private:
  FrameMcapWriter& writer_;
  ViewSettings view_;
  std::uint16_t plan_ = 0, estimate_ = 0;
  std::array<std::uint16_t, kViewChannels.size()> view_channels_{};
};

// ROS 2's messages: what the ROS 2 topics carry of the plan, the mounting as /tf_static, and the overlay.
class RunRecorder::Ros2PlanChannels : public PlanChannels {
 public:
  Ros2PlanChannels(McapWriter& mcap, const ViewSettings& view)
      : mcap_(mcap),
        view_(view),
        overlay_(add_ros2_channel(mcap, ros2::kCompressedImageType, kOverlayTopic, ros2::kSensorDataQos)) {
    for (std::size_t c = 0; c < kRos2PlanTopics.size(); ++c) {
      channels_[c] = add_ros2_channel(mcap, *kRos2PlanTopics[c].type, kRos2PlanTopics[c].topic, kRos2PlanTopics[c].qos);
    }
    if (body_camera_transform(view_)) {
      static_tf_ = add_ros2_channel(mcap, ros2::kTfMessageType, kTfStaticTopic, ros2::kStaticTransformQos);
    }
  }

  void write(const PlanOutcome& e, std::uint32_t sequence, std::uint64_t log_ns, std::uint64_t capture_ns) override {
    if (static_tf_ && !static_tf_written_) {  // once, with the first frame: `ros2 bag play` latches it
      mcap_.write(*static_tf_, sequence, log_ns, capture_ns,
                  *ros2_static_transforms(view_, static_cast<std::int64_t>(capture_ns)));
      static_tf_written_ = true;
    }
    for (const Ros2PlanMessage& m : ros2_plan_messages(e, view_)) {
      mcap_.write(channels_[m.channel], sequence, log_ns, capture_ns, m.cdr);
    }
    if (!e.perception) return;
    const ros2::Header header(e.frame.times.capture_ns, kCameraFrameId);
    mcap_.write(overlay_, sequence, log_ns, capture_ns,
                ros2::encode(ros2::CompressedImage{header, "jpeg",
                                                   FrameView(e.frame, e.planned, e.perception, view_).overlay_jpeg()}));
  }

 private:
  McapWriter& mcap_;
  ViewSettings view_;
  std::uint16_t overlay_;
  std::array<std::uint16_t, kRos2PlanTopics.size()> channels_{};
  std::optional<std::uint16_t> static_tf_;  // none for a mounting no rotation says
  bool static_tf_written_ = false;
};

RunRecorder::RunRecorder(const std::string& path, const ViewSettings& view, RecordProfile profile,
                         std::size_t queue_capacity)
    : path_(path), writer_(path, profile), capacity_(std::max<std::size_t>(1, queue_capacity)) {
  if (profile == RecordProfile::ros2) {
    plan_channels_ = std::make_unique<Ros2PlanChannels>(writer_.mcap(), view);
  } else {
    plan_channels_ = std::make_unique<FoxglovePlanChannels>(writer_, view);
  }
  thread_ = std::thread([this] { write_queued(); });
}

RunRecorder::~RunRecorder() {
  try {
    close();
  } catch (const Error&) {  // a destructor cannot report it; close() does
  }
}

void RunRecorder::offer(const PlanOutcome& entry) {
  {
    const std::lock_guard lock(mutex_);
    if (closing_ || failure_) return;
    if (queue_.size() == capacity_) {
      queue_.pop_front();
      ++dropped_;
    }
    queue_.push_back(entry);
  }
  changed_.notify_one();
}

void RunRecorder::note_reply(const Reply& reply) {
  if (!carries_target(reply)) return;
  {
    const std::lock_guard lock(mutex_);
    if (closing_ || failure_) return;
    if (replies_.size() == kMaxQueuedReplies) {
      replies_.pop_front();
      ++replies_dropped_;
    }
    replies_.push_back(reply);
  }
  changed_.notify_one();
}

// Called and returns with the lock held; writes without it.
void RunRecorder::write_replies(std::unique_lock<std::mutex>& lock) {
  std::deque<Reply> replies;
  replies.swap(replies_);
  lock.unlock();
  try {
    for (const Reply& r : replies) {
      writer_.write_target(r.frame_sequence, r.frame_reference_ns, r.sent_ns, *r.sent, degrees_to_radians(r.yaw_deg));
    }
  } catch (const Error&) {
    lock.lock();  // the caller notes the failure under the lock
    throw;
  }
  lock.lock();
}

void RunRecorder::write_queued() {
  std::unique_lock lock(mutex_);
  while (true) {
    changed_.wait(lock, [this] { return closing_ || !queue_.empty() || !replies_.empty(); });
    try {
      write_replies(lock);
    } catch (const Error& error) {
      failure_ = error.what();
      queue_.clear();
      return;
    }
    if (queue_.empty()) {
      if (closing_) return;  // all written
      continue;
    }
    PlanOutcome e = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    try {
      writer_.write(e.payloads ? *e.payloads : FrameMessage{}, e.frame, e.received_ns);
      const auto log_ns = static_cast<std::uint64_t>(std::max(e.planned.timeline.planned_ns, e.received_ns));
      plan_channels_->write(e, static_cast<std::uint32_t>(e.frame.sequence), log_ns,
                            static_cast<std::uint64_t>(e.frame.times.capture_ns));
      lock.lock();
      ++written_;
    } catch (const Error& error) {
      lock.lock();
      failure_ = error.what();
      queue_.clear();
      return;
    }
  }
}

void RunRecorder::finish(ServerLog& log) {
  try {
    close();
    const std::uint64_t replies_lost = [this] {
      const std::lock_guard lock(mutex_);
      return replies_dropped_;
    }();
    log.say("vision: recorded ", written(), " frames to ", path_,
            dropped() ? ", " + std::to_string(dropped()) + " dropped (the disk fell behind)" : std::string(),
            replies_lost ? ", " + std::to_string(replies_lost) + " targets sent not recorded" : std::string(), "\n");
  } catch (const Error& e) {
    log.say("vision: ", e.what(), "\n");
  }
}

void RunRecorder::close() {
  {
    const std::lock_guard lock(mutex_);
    if (closing_) return;
    closing_ = true;
  }
  changed_.notify_one();
  thread_.join();
  if (failure_) throw Error(ErrorCode::unreadable_file, "recording stopped: " + *failure_);
  writer_.close();
}

std::uint64_t RunRecorder::written() const {
  const std::lock_guard lock(mutex_);
  return written_;
}

std::uint64_t RunRecorder::dropped() const {
  const std::lock_guard lock(mutex_);
  return dropped_;
}

}  // namespace swoop
