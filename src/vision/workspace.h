#pragma once
// Where the drone and its targets can be: a box in the world frame and a largest tilt. A pose or a target
// outside it is refused with a reason: finite but absurd numbers (x = 3e38 from a broken or hostile bridge)
// would otherwise give absurd targets.

#include <optional>
#include <string>

#include "core/config_table.h"
#include "geometry/frames.h"
#include "geometry/mounting.h"

namespace swoop {

struct Workspace {
  Eigen::Vector3d min_m{-1000.0, -1000.0, -100.0};
  Eigen::Vector3d max_m{1000.0, 1000.0, 1000.0};
  double max_tilt_rad = 1.5707963267948966;  // roll and pitch: a drone that grasps does not fly inverted

  // Why `pose` lies outside; nothing when it lies inside.
  std::optional<std::string> refuses(const DronePose& pose) const;
  std::optional<std::string> refuses(const Position<WorldFrame>& target) const;
};

// The "vision.workspace" section of the configuration.
const ConfigTable<Workspace>& workspace_fields();

}  // namespace swoop
