#pragma once
// The drone poses the bridge sent, by receipt time, so that a frame is placed
// in the world with the pose the drone had when the frame was captured, not
// the pose of whichever request happens to come next. Between two poses the
// pose is interpolated (angles along the shorter way). After the newest pose
// it is that pose (the vision server waits for the next pose first, so that
// this is rare) or extrapolated at the velocity between the newest two, which
// spares the wait for the bridge's next pose: one bridge period of latency.
// Outside the poses, only within a tolerance, else there is no pose.

#include <cstdint>
#include <deque>
#include <optional>

#include "core/enum_names.h"
#include "geometry/mounting.h"

namespace swoop {

enum class PoseAtCapture { interpolate, extrapolate };
inline constexpr EnumNames<PoseAtCapture, 2> kPoseAtCaptureNames{
    {{{PoseAtCapture::interpolate, "interpolate"}, {PoseAtCapture::extrapolate, "extrapolate"}}}, "pose at capture"};

class PoseHistory {
 public:
  // `tolerance_s`: how far before the oldest or after the newest pose a time may lie and still get it (the
  // server gives its serving.max_pose_gap_s).
  // `keep_s`: poses older than this (behind the newest) are dropped.
  // `after_newest`: extrapolate, or hold the newest pose (interpolate).
  static constexpr double kDefaultKeep_s = 5.0;
  explicit PoseHistory(double tolerance_s, double keep_s = kDefaultKeep_s,
                       PoseAtCapture after_newest = PoseAtCapture::interpolate);

  void add(const DronePose& pose, std::int64_t time_ns);  // out-of-order times are ignored
  std::optional<DronePose> at(std::int64_t time_ns) const;
  std::size_t size() const { return poses_.size(); }

 private:
  struct Sample {
    std::int64_t time_ns;
    DronePose pose;
  };
  std::optional<DronePose> after_newest(std::int64_t time_ns) const;
  std::deque<Sample> poses_;
  std::int64_t tolerance_ns_, keep_ns_;
  PoseAtCapture after_newest_;
};

}  // namespace swoop
