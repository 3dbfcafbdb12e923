#pragma once
// The whole configuration of swoop, a section per library: "cloud", "grasp", "mounting", "pose_convention",
// "segmentation" and "vision". Each section is read by its library's table (core/config_table.h), so every
// setting has one key, one default and one description. A file gives any subset; the command line's overrides
// (`--set section.key=value` and the flags that stand for settings) are read over it. `swoop config --defaults`
// prints the whole configuration with its descriptions: config/default.json is that print.

#include <nlohmann/json.hpp>
#include <string>

#include "core/config_table.h"
#include "grasp/grasp_planner.h"
#include "segmentation/segmenter.h"
#include "vision/perception.h"
#include "vision/pose_history.h"
#include "vision/reply_policy.h"
#include "vision/server_keys.h"
#include "vision/target_smoother.h"
#include "vision/workspace.h"

namespace swoop {

// When the vision server answers with a plan, and with which one.
struct ServingConfig {
  double max_frame_age_s = 0.5;  // a frame older than this (since capture) is never used
  // A frame stamped further ahead of this machine's clock is refused: a camera clock gone wrong, or a forger
  // whose frames would never age and so crowd out the real ones.
  double max_capture_lead_s = 0.2;
  double max_pose_gap_s = 0.1;  // no bridge pose this close to a frame's capture time: no target
  // interpolate: wait for the bridge's first pose after the capture (exact, one bridge period later);
  // extrapolate: plan at once, moving the newest pose on at the velocity between the newest two.
  PoseAtCapture pose_at_capture = PoseAtCapture::interpolate;
  bool age_from_receipt = false;  // for camera clocks not synchronised with this machine's
  SmoothingConfig smoothing;
  Workspace workspace;  // poses and targets outside it are refused with the reason
};

inline Freshness freshness_of(const ServingConfig& s) { return {s.max_frame_age_s, s.max_capture_lead_s}; }

struct SwoopConfig {
  PlannerConfig planner;         // "cloud", "grasp", "mounting", "pose_convention"
  SegmenterConfig segmentation;  // "segmentation"; the geometric depth range is the cloud's (segmenter_config)
  TargetSelection target;        // "vision": target_class, target_policy
  ServingConfig serving;         // "vision": the rest
  LinkKeys security;             // "vision.security"
};

const ConfigTable<SwoopConfig>& swoop_config_fields();

// Reads `file` over `base`. Throws swoop::Error(invalid_config) naming `source`, the section and the key.
SwoopConfig swoop_config_from_json(const nlohmann::json& file, const std::string& source, SwoopConfig base = {});
SwoopConfig load_swoop_config(const std::string& path);  // read_json_file's errors too
nlohmann::json to_json(const SwoopConfig& config);
// The whole configuration as config/default.json holds it: commented JSON, one description per key.
std::string described_config(const SwoopConfig& config);

// The segmenters keep the depth the cloud stage keeps.
SegmenterConfig segmenter_config(const SwoopConfig& config);
PerceptionConfig perception_config(const SwoopConfig& config);

}  // namespace swoop
