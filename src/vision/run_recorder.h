#pragma once
// `swoop vision --record FILE`: what the server received and what it planned
// from it, in MCAP (recording/frame_mcap.h), written on a thread of its own through a
// short queue, so a slow disk never delays a plan or a reply: when the queue is
// full the oldest waiting frame is dropped, and counted. Each frame's plan goes
// to /swoop/plan as JSON: sequence, target (x, y, z in metres, yaw in degrees,
// label, confidence) or reason, and the stage times of latency.h in ms; and
// what the live view shows of it (view_messages.h: overlay, cloud, scene, /tf).
// With the ROS 2 profile (recording/frame_mcap.h), the plans go as the ROS 2
// topics carry them (ros2_plan_messages.h) and the overlay as a
// sensor_msgs/CompressedImage; there is no /swoop/plan (JSON is not CDR).

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "geometry/frames.h"
#include "recording/frame_mcap.h"
#include "vision/plan_observer.h"
#include "vision/reply.h"
#include "vision/view_messages.h"

namespace swoop {

class RunRecorder : public PlanObserver {
 public:
  // Throws swoop::Error(unreadable_file) when the file cannot be created.
  RunRecorder(const std::string& path, const ViewSettings& view, RecordProfile profile = RecordProfile::foxglove,
              std::size_t queue_capacity = 4);
  ~RunRecorder();  // as close(), errors unreported
  RunRecorder(const RunRecorder&) = delete;
  RunRecorder& operator=(const RunRecorder&) = delete;

  void offer(const PlanOutcome& outcome) override;
  // The targets the bridge was sent go to /swoop/target (each frame's own estimate to /swoop/estimate).
  void note_reply(const Reply& reply) override;
  // Writes what is queued and closes the file. Throws swoop::Error(unreadable_file) if a write failed.
  void close();
  void finish(ServerLog& log) override;  // close(), and what it wrote, dropped, or why it failed

  std::uint64_t written() const;
  std::uint64_t dropped() const;

 private:
  class PlanChannels;  // where a plan goes, in the file's profile
  class FoxglovePlanChannels;
  class Ros2PlanChannels;

  void write_queued();
  void write_replies(std::unique_lock<std::mutex>& lock);

  std::string path_;
  FrameMcapWriter writer_;
  std::unique_ptr<PlanChannels> plan_channels_;
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<PlanOutcome> queue_;
  std::deque<Reply> replies_;  // a few a frame, small: kept to kMaxQueuedReplies, the oldest dropped
  static constexpr std::size_t kMaxQueuedReplies = 64;
  bool closing_ = false;
  std::uint64_t written_ = 0, dropped_ = 0, replies_dropped_ = 0;
  std::optional<std::string> failure_;
  std::thread thread_;
};

}  // namespace swoop
