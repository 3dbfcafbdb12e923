#pragma once
// The drone poses the bridge sent, by receipt time, so that a frame is placed
// in the world with the pose the drone had when the frame was captured, not
// the pose of whichever request happens to come next. Between two poses the
// pose is interpolated (angles along the shorter way); outside them the
// nearest pose is used only within a tolerance, else there is no pose.

#include <cstdint>
#include <deque>
#include <optional>

#include "geometry/mounting.h"

namespace swoop {

class PoseHistory {
 public:
  // `tolerance_s`: how far before the oldest or after the newest pose a time may lie and still get it.
  // `keep_s`: poses older than this (behind the newest) are dropped.
  explicit PoseHistory(double tolerance_s = 0.1, double keep_s = 5.0);

  void add(const DronePose& pose, std::int64_t time_ns);  // out-of-order times are ignored
  std::optional<DronePose> at(std::int64_t time_ns) const;
  std::size_t size() const { return poses_.size(); }

 private:
  struct Sample {
    std::int64_t time_ns;
    DronePose pose;
  };
  std::deque<Sample> poses_;
  std::int64_t tolerance_ns_, keep_ns_;
};

}  // namespace swoop
