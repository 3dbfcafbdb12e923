#include "vision/workspace.h"

#include <cmath>
#include <sstream>

#include "geometry/config_values.h"

namespace swoop {

namespace {

std::optional<std::string> outside_box(const Workspace& w, const Eigen::Vector3d& p, const char* what) {
  if ((p.array() >= w.min_m.array()).all() && (p.array() <= w.max_m.array()).all()) return std::nullopt;
  std::ostringstream text;
  text << what << " (" << p.x() << ", " << p.y() << ", " << p.z() << ") m lies outside the workspace (" << w.min_m.x()
       << ", " << w.min_m.y() << ", " << w.min_m.z() << ") .. (" << w.max_m.x() << ", " << w.max_m.y() << ", "
       << w.max_m.z() << ") m";
  return text.str();
}

}  // namespace

std::optional<std::string> Workspace::refuses(const DronePose& pose) const {
  if (auto why = outside_box(*this, pose.position_m, "drone pose")) return why;
  const double tilt = std::max(std::abs(pose.attitude.roll_rad), std::abs(pose.attitude.pitch_rad));
  if (tilt > max_tilt_rad) {
    return "drone pose tilted " + std::to_string(tilt) + " rad, more than the workspace's " +
           std::to_string(max_tilt_rad) + " rad";
  }
  return std::nullopt;
}

std::optional<std::string> Workspace::refuses(const Position<WorldFrame>& target) const {
  return outside_box(*this, target.metres, "target");
}

const ConfigTable<Workspace>& workspace_fields() {
  static const ConfigTable<Workspace> table = [] {
    ConfigTable<Workspace> t;
    t.value("min_m", "m", "world-frame corner of the box poses and targets must lie in", &Workspace::min_m)
        .value("max_m", "m", "its opposite corner", &Workspace::max_m)
        .value("max_tilt_rad", "rad", "poses rolled or pitched further are refused", &Workspace::max_tilt_rad,
               Bound::positive)
        .check([](const Workspace& w) {
          if (!(w.min_m.array() < w.max_m.array()).all()) {
            throw std::invalid_argument("min_m must lie below max_m on every axis");
          }
        });
    return t;
  }();
  return table;
}

}  // namespace swoop
