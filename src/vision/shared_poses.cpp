#include "vision/shared_poses.h"

namespace swoop {

SharedPoses::SharedPoses(double tolerance_s, PoseAtCapture mode)
    : history_(tolerance_s, PoseHistory::kDefaultKeep_s, mode),
      wait_(mode == PoseAtCapture::extrapolate
                ? std::chrono::nanoseconds(0)
                : std::chrono::nanoseconds(static_cast<std::int64_t>(tolerance_s * 1e9))) {}

void SharedPoses::add(const DronePose& pose, std::int64_t steady_ns) {
  const std::lock_guard lock(mutex_);
  history_.add(pose, steady_ns);
  newest_ns_ = steady_ns;  // the newest to arrive
  arrived_.notify_all();
}

std::optional<DronePose> SharedPoses::at(std::int64_t steady_ns) {
  std::unique_lock lock(mutex_);
  arrived_.wait_for(lock, wait_, [&] { return newest_ns_ >= steady_ns; });
  return history_.at(steady_ns);
}

}  // namespace swoop
