#pragma once
// The "vision" section of the configuration file: which segmenter, which
// target, how old a frame may be, how the output is smoothed. The planner
// sections of the same file are read by load_planner_config (grasp/planner_config_json.h).

#include <nlohmann/json.hpp>
#include <string>

#include "transport/link_security.h"
#include "vision/perception.h"
#include "vision/pose_history.h"
#include "vision/target_smoother.h"
#include "vision/workspace.h"

namespace swoop {

struct VisionSettings {
  SegmenterKind segmenter = SegmenterKind::geometric;
  YoloxConfig yolox;                 // for the yolox segmenter
  bool detect_then_track = false;    // yolox: the detector on its own thread (see detect_then_track.h)
  double max_detection_age_s = 0.5;  // detect-then-track: older detections label nothing
  TargetSelection target;
  double max_frame_age_s = 0.5;
  double max_capture_lead_s = 0.2;  // frames stamped further ahead of this machine's clock are refused
  PoseAtCapture pose_at_capture = PoseAtCapture::interpolate;
  SmoothingConfig smoothing;
  Workspace workspace;
  LinkKeys security;
};

// {"segmenter", "detect_then_track", "max_detection_age_s", "target_class", "target_policy", "max_frame_age_s",
//  "max_capture_lead_s", "pose_at_capture",
//  "smoothing": {"mode", "window", "gate_m", "relock_after", "max_age_s"},
//  "workspace": {"min_m": [x, y, z], "max_m": [x, y, z], "max_tilt_rad"},
//  "security": {"curve_key", "curve_clients", "plain_frames", "plain_bridge"},
//  "yolox": {"model_path", "input_size_px", "score_threshold", "nms_iou", "threads"}}, every key optional, unknown keys
// errors. A file without a "vision" section gives the defaults. Throws swoop::Error(invalid_config) and
// read_json_file's errors.
VisionSettings vision_settings_from_json(const nlohmann::json& file, const std::string& source);
VisionSettings load_vision_settings(const std::string& path);
nlohmann::json to_json(const VisionSettings& settings);

}  // namespace swoop
