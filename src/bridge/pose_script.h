#pragma once
// The drone poses the bridge stand-in feeds to the vision server: fixed, read
// from a CSV file, or a straight path between two poses over a duration.

#include <string>
#include <vector>

#include "geometry/mounting.h"

namespace swoop {

struct TimedPose {
  double time_s = 0.0;  // since the start of the script
  DronePose pose;
};

class PoseScript {
 public:
  static PoseScript fixed(const DronePose& pose);
  // Rows "time_s,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad", a header line allowed, time increasing.
  // Throws swoop::Error: file_not_found, malformed_message naming the line.
  static PoseScript from_csv(const std::string& path);
  static PoseScript straight(const DronePose& from, const DronePose& to, double duration_s);

  // The pose at `time_s`: linear between samples, held after the last (or repeated when looping).
  DronePose at(double time_s) const;
  double duration_s() const { return samples_.back().time_s; }
  void set_loop(bool loop) { loop_ = loop; }

 private:
  explicit PoseScript(std::vector<TimedPose> samples) : samples_(std::move(samples)) {}
  std::vector<TimedPose> samples_;
  bool loop_ = false;
};

}  // namespace swoop
