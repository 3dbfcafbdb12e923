#include "bridge/pose_script.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/error.h"

namespace swoop {

namespace {

DronePose blend(const DronePose& a, const DronePose& b, double t) {
  DronePose p;
  p.position_m = (1 - t) * a.position_m + t * b.position_m;
  p.attitude.roll_rad = (1 - t) * a.attitude.roll_rad + t * b.attitude.roll_rad;
  p.attitude.pitch_rad = (1 - t) * a.attitude.pitch_rad + t * b.attitude.pitch_rad;
  p.attitude.yaw_rad = (1 - t) * a.attitude.yaw_rad + t * b.attitude.yaw_rad;
  return p;
}

std::optional<TimedPose> parse_row(const std::string& line) {
  std::stringstream row(line);
  std::vector<double> v;
  std::string cell;
  while (std::getline(row, cell, ',')) {
    std::size_t used = 0;
    try {
      v.push_back(std::stod(cell, &used));
    } catch (const std::exception&) {
      return std::nullopt;
    }
    if (!std::isfinite(v.back())) return std::nullopt;
  }
  if (v.size() != 7) return std::nullopt;
  return TimedPose{v[0], {{v[1], v[2], v[3]}, {v[4], v[5], v[6]}}};
}

}  // namespace

PoseScript PoseScript::fixed(const DronePose& pose) { return PoseScript({{0.0, pose}}); }

PoseScript PoseScript::straight(const DronePose& from, const DronePose& to, double duration_s) {
  if (!(duration_s > 0.0)) throw Error(ErrorCode::invalid_argument, "a path needs a positive duration");
  return PoseScript({{0.0, from}, {duration_s, to}});
}

PoseScript PoseScript::from_csv(const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error(ErrorCode::file_not_found, path + ": no such pose file");
  std::ifstream in(path);
  std::vector<TimedPose> samples;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const auto row = parse_row(line);
    if (number == 1 && std::isalpha(static_cast<unsigned char>(line.front()))) continue;  // a header
    if (!row || (!samples.empty() && row->time_s <= samples.back().time_s)) {
      throw Error(ErrorCode::malformed_message,
                  path + ":" + std::to_string(number) + ": expected time_s,x,y,z,roll,pitch,yaw with time increasing");
    }
    samples.push_back(*row);
  }
  if (samples.empty()) throw Error(ErrorCode::malformed_message, path + ": no poses");
  return PoseScript(std::move(samples));
}

DronePose PoseScript::at(double time_s) const {
  if (loop_ && duration_s() > 0.0) time_s = std::fmod(time_s, duration_s());
  if (time_s <= samples_.front().time_s) return samples_.front().pose;
  for (std::size_t i = 1; i < samples_.size(); ++i) {
    if (time_s <= samples_[i].time_s) {
      const TimedPose& a = samples_[i - 1];
      const TimedPose& b = samples_[i];
      return blend(a.pose, b.pose, (time_s - a.time_s) / (b.time_s - a.time_s));
    }
  }
  return samples_.back().pose;
}

}  // namespace swoop
