#pragma once
// JSON files: camera intrinsics (Open3D's PinholeCameraIntrinsic layout or
// named fields) and drone poses. Every failure is a swoop::Error naming the
// file and the problem. (The planner's settings: each library's table, joined in vision/vision_config.h.)

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "geometry/camera_intrinsics.h"
#include "geometry/mounting.h"

namespace swoop {

// Reads and parses a JSON file: file_not_found, unreadable_file or malformed_json.
nlohmann::json read_json_file(const std::string& path);

// Open3D layout: {"width", "height", "intrinsic_matrix": 9 numbers, column-major}.
// Named layout: {"width", "height", "fx", "fy", "cx" (or "ppx"), "cy" (or "ppy")}, optional
// "depth_scale_m_per_unit" (or "depth_png_scale_m_per_unit", "depth_scale"), "distortion"
// (or "model") and "coeffs". Other keys are ignored: such files often carry notes.
CameraIntrinsics intrinsics_from_json(const nlohmann::json& j, const std::string& source);
CameraIntrinsics load_intrinsics(const std::string& path);
nlohmann::json to_json(const CameraIntrinsics& intrinsics);

// {"x", "y", "z" (metres), "roll", "pitch", "yaw" (radians)}, as the bridge sends it.
DronePose pose_from_json(const nlohmann::json& j, const std::string& source);
DronePose load_pose(const std::string& path);

}  // namespace swoop
