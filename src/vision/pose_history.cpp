#include "vision/pose_history.h"

#include <cmath>
#include <numbers>

namespace swoop {

namespace {

double angle_between(double a, double b, double t) {
  const double difference = std::remainder(b - a, 2.0 * std::numbers::pi);  // the shorter way round
  return a + t * difference;
}

// t in [0, 1] interpolates; t > 1 extrapolates at the velocity from a to b.
DronePose interpolate(const DronePose& a, const DronePose& b, double t) {
  DronePose p;
  p.position_m = a.position_m + t * (b.position_m - a.position_m);
  p.attitude.roll_rad = angle_between(a.attitude.roll_rad, b.attitude.roll_rad, t);
  p.attitude.pitch_rad = angle_between(a.attitude.pitch_rad, b.attitude.pitch_rad, t);
  p.attitude.yaw_rad = angle_between(a.attitude.yaw_rad, b.attitude.yaw_rad, t);
  return p;
}

}  // namespace

PoseHistory::PoseHistory(double tolerance_s, double keep_s, PoseAtCapture after_newest)
    : tolerance_ns_(static_cast<std::int64_t>(tolerance_s * 1e9)),
      keep_ns_(static_cast<std::int64_t>(keep_s * 1e9)),
      after_newest_(after_newest) {}

void PoseHistory::add(const DronePose& pose, std::int64_t time_ns) {
  if (!poses_.empty() && time_ns <= poses_.back().time_ns) {
    if (poses_.back().time_ns - time_ns <= keep_ns_) return;  // out of order: ignored
    // Further back than the history reaches: this machine's clock stepped back. The old clock's history means
    // nothing against frames stamped on the new one, and skipping every pose until the clock caught up again
    // would leave the drone without targets for as long.
    poses_.clear();
  }
  poses_.push_back({time_ns, pose});
  while (poses_.front().time_ns < time_ns - keep_ns_) poses_.pop_front();
}

std::optional<DronePose> PoseHistory::at(std::int64_t time_ns) const {
  if (poses_.empty()) return std::nullopt;
  if (time_ns <= poses_.front().time_ns) {
    if (poses_.front().time_ns - time_ns > tolerance_ns_) return std::nullopt;
    return poses_.front().pose;
  }
  if (time_ns >= poses_.back().time_ns) return after_newest(time_ns);
  for (std::size_t i = 1; i < poses_.size(); ++i) {
    const Sample& b = poses_[i];
    if (time_ns > b.time_ns) continue;
    const Sample& a = poses_[i - 1];
    const double t = static_cast<double>(time_ns - a.time_ns) / static_cast<double>(b.time_ns - a.time_ns);
    return interpolate(a.pose, b.pose, t);
  }
  return poses_.back().pose;
}

// A velocity from two poses further apart than the tolerance (the bridge was away) is not trusted: held.
std::optional<DronePose> PoseHistory::after_newest(std::int64_t time_ns) const {
  const Sample& b = poses_.back();
  if (time_ns - b.time_ns > tolerance_ns_) return std::nullopt;
  if (after_newest_ == PoseAtCapture::interpolate || poses_.size() < 2) return b.pose;
  const Sample& a = poses_[poses_.size() - 2];
  if (b.time_ns - a.time_ns > tolerance_ns_) return b.pose;
  return interpolate(a.pose, b.pose,
                     static_cast<double>(time_ns - a.time_ns) / static_cast<double>(b.time_ns - a.time_ns));
}

}  // namespace swoop
