#include "io/json_config.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "io/json_fields.h"

namespace swoop {

using nlohmann::json;

using namespace json_fields;

json read_json_file(const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error(ErrorCode::file_not_found, path + ": no such file");
  std::ifstream in(path);
  if (!in) throw Error(ErrorCode::unreadable_file, path + ": cannot be opened for reading");
  try {
    return json::parse(in, nullptr, true, /*ignore_comments=*/true);  // config/default.json has comments
  } catch (const json::parse_error& e) {
    throw Error(ErrorCode::malformed_json, path + ": malformed JSON at byte " + std::to_string(e.byte));
  } catch (const json::exception& e) {  // out_of_range: a number beyond double, such as 1e999
    throw Error(ErrorCode::malformed_json, path + ": malformed JSON (" + e.what() + ")");
  }
}

namespace {

// A row-major K beside named fields (as 6-DoF GraspNet writes it) must say the same.
void check_row_major_k(const json& j, const CameraIntrinsics& k, const std::string& source) {
  const auto m = numbers(j, "K_row_major", 9, source);
  const double named[] = {k.fx_px, k.fy_px, k.cx_px, k.cy_px}, in_k[] = {m[0], m[4], m[2], m[5]};
  for (int i = 0; i < 4; ++i) {
    if (std::abs(named[i] - in_k[i]) > 1e-6 * std::max(1.0, std::abs(named[i]))) {
      fail(source, "'K_row_major' disagrees with fx, fy, cx, cy");
    }
  }
}

}  // namespace

CameraIntrinsics intrinsics_from_json(const json& j, const std::string& source) {
  if (!j.is_object()) fail(source, "intrinsics must be a JSON object");
  // Every key is known: a scale under another name (YCB-Video's "depth_png_scale") would otherwise be ignored
  // and the depth read in the wrong unit.
  reject_unknown(j,
                 {"width", "height", "intrinsic_matrix", "fx", "fy", "cx", "cy", "ppx", "ppy", "K_row_major",
                  "depth_scale_m_per_unit", "depth_png_scale_m_per_unit", "depth_scale", "distortion", "model",
                  "coeffs", "note", "comment"},
                 source);
  for (const char* free_text : {"note", "comment"}) {
    if (j.contains(free_text)) text(j, free_text, source);
  }
  CameraIntrinsics k;
  k.width_px = integer(j, "width", source);
  k.height_px = integer(j, "height", source);
  if (j.contains("intrinsic_matrix")) {
    const auto m = numbers(j, "intrinsic_matrix", 9, source);  // column-major 3x3
    k.fx_px = m[0];
    k.fy_px = m[4];
    k.cx_px = m[6];
    k.cy_px = m[7];
  } else if (j.contains("K_row_major") && !j.contains("fx")) {
    const auto m = numbers(j, "K_row_major", 9, source);
    k.fx_px = m[0];
    k.fy_px = m[4];
    k.cx_px = m[2];
    k.cy_px = m[5];
  } else {
    k.fx_px = number(j, "fx", source);
    k.fy_px = number(j, "fy", source);
    const char* cx = first_of(j, {"cx", "ppx"});
    const char* cy = first_of(j, {"cy", "ppy"});
    k.cx_px = number(j, cx ? cx : "cx", source);
    k.cy_px = number(j, cy ? cy : "cy", source);
  }
  if (const char* key = first_of(j, {"depth_scale_m_per_unit", "depth_png_scale_m_per_unit", "depth_scale"})) {
    k.depth_scale_m_per_unit = number(j, key, source);
  }
  if (const char* key = first_of(j, {"distortion", "model"})) {
    k.distortion = enum_field(j, key, source, [](const std::string& t) { return kDistortionNames.parse(t); });
  }
  if (j.contains("K_row_major")) check_row_major_k(j, k, source);
  if (j.contains("coeffs")) {
    const auto c = numbers(j, "coeffs", 5, source);
    std::copy(c.begin(), c.end(), k.coeffs.begin());
  }
  try {
    validate(k);
  } catch (const std::invalid_argument& e) {
    fail(source, e.what());
  }
  return k;
}

CameraIntrinsics load_intrinsics(const std::string& path) { return intrinsics_from_json(read_json_file(path), path); }

json to_json(const CameraIntrinsics& k) {
  return {{"width", k.width_px},
          {"height", k.height_px},
          {"fx", k.fx_px},
          {"fy", k.fy_px},
          {"cx", k.cx_px},
          {"cy", k.cy_px},
          {"depth_scale_m_per_unit", k.depth_scale_m_per_unit},
          {"distortion", kDistortionNames.name(k.distortion)},
          {"coeffs", k.coeffs}};
}

DronePose pose_from_json(const json& j, const std::string& source) {
  reject_unknown(j, {"x", "y", "z", "roll", "pitch", "yaw"}, source);
  DronePose pose;
  pose.position_m = {number(j, "x", source), number(j, "y", source), number(j, "z", source)};
  pose.attitude = {number(j, "roll", source), number(j, "pitch", source), number(j, "yaw", source)};
  if (!pose.position_m.allFinite() || !std::isfinite(pose.attitude.roll_rad) ||
      !std::isfinite(pose.attitude.pitch_rad) || !std::isfinite(pose.attitude.yaw_rad)) {
    fail(source, "pose values must be finite");
  }
  return pose;
}

DronePose load_pose(const std::string& path) { return pose_from_json(read_json_file(path), path); }

}  // namespace swoop
