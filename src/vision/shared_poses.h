#pragma once
// The drone poses between the threads that add them (the bridge's requests, a
// pose topic) and the planner that reads them at each frame's capture time.

#include <condition_variable>
#include <mutex>
#include <optional>

#include "vision/pose_history.h"

namespace swoop {

class SharedPoses {
 public:
  // tolerance_s: as PoseHistory's; to interpolate, at() waits up to it for a pose after the time asked.
  SharedPoses(double tolerance_s, PoseAtCapture mode);
  void add(const DronePose& pose, std::int64_t steady_ns);
  // The pose at `steady_ns` (PoseHistory::at); to interpolate, waiting up to the tolerance for a pose after it.
  std::optional<DronePose> at(std::int64_t steady_ns);

 private:
  std::mutex mutex_;
  std::condition_variable arrived_;
  PoseHistory history_;
  std::chrono::nanoseconds wait_;
  std::int64_t newest_ns_ = 0;
};

}  // namespace swoop
