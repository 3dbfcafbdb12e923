#include "vision/vision_config.h"

#include "io/json_config.h"
#include "io/json_fields.h"

namespace swoop {

using namespace json_fields;

namespace {

void read_smoothing(const json& j, SmoothingConfig& s, const std::string& where) {
  reject_unknown(j, {"mode", "window", "gate_m", "relock_after", "max_age_s"}, where);
  if (j.contains("mode"))
    s.mode = enum_field(j, "mode", where, [](const std::string& t) { return kSmoothingNames.parse(t); });
  const auto count = [&](const char* key) {
    const int n = integer(j, key, where);
    if (n < 1) fail(where, std::string(key) + " must be at least 1");
    return static_cast<std::size_t>(n);
  };
  if (j.contains("window")) s.window = count("window");
  if (j.contains("relock_after")) s.relock_after = count("relock_after");
  if (j.contains("gate_m")) s.gate_m = number(j, "gate_m", where);
  if (j.contains("max_age_s")) s.max_age_s = number(j, "max_age_s", where);
  if (!(s.gate_m > 0.0) || !(s.max_age_s > 0.0)) fail(where, "gate_m and max_age_s must be positive");
}

void read_workspace(const json& j, Workspace& w, const std::string& where) {
  reject_unknown(j, {"min_m", "max_m", "max_tilt_rad"}, where);
  if (j.contains("min_m")) w.min_m = vector3(j, "min_m", where);
  if (j.contains("max_m")) w.max_m = vector3(j, "max_m", where);
  if (j.contains("max_tilt_rad")) w.max_tilt_rad = number(j, "max_tilt_rad", where);
  if (!(w.min_m.array() < w.max_m.array()).all()) fail(where, "min_m must lie below max_m on every axis");
  if (!(w.max_tilt_rad > 0.0)) fail(where, "max_tilt_rad must be positive");
}

void read_security(const json& j, LinkKeys& k, const std::string& where) {
  reject_unknown(j, {"curve_key", "curve_clients", "plain_frames", "plain_bridge"}, where);
  if (j.contains("curve_key")) k.curve_key = text(j, "curve_key", where);
  if (j.contains("curve_clients")) k.curve_clients = text(j, "curve_clients", where);
  if (j.contains("plain_frames")) k.plain_frames = boolean(j, "plain_frames", where);
  if (j.contains("plain_bridge")) k.plain_bridge = boolean(j, "plain_bridge", where);
}

void read_yolox(const json& j, YoloxConfig& y, const std::string& where) {
  reject_unknown(j, {"model_path", "input_size_px", "score_threshold", "nms_iou", "threads"}, where);
  if (j.contains("model_path")) y.model_path = text(j, "model_path", where);
  if (j.contains("input_size_px")) y.input_size_px = integer(j, "input_size_px", where);
  if (j.contains("score_threshold")) y.score_threshold = static_cast<float>(number(j, "score_threshold", where));
  if (j.contains("nms_iou")) y.nms_iou = static_cast<float>(number(j, "nms_iou", where));
  if (j.contains("threads")) y.threads = integer(j, "threads", where);
  try {
    validate(y);
  } catch (const Error& e) {
    fail(where, e.what());
  }
}

}  // namespace

VisionSettings vision_settings_from_json(const json& file, const std::string& source) {
  VisionSettings v;
  if (!file.is_object() || !file.contains("vision")) return v;
  const json& j = file["vision"];
  const std::string where = source + ": vision";
  reject_unknown(
      j,
      {"segmenter", "detect_then_track", "max_detection_age_s", "target_class", "target_policy", "max_frame_age_s",
       "max_capture_lead_s", "pose_at_capture", "smoothing", "workspace", "security", "yolox"},
      where);
  if (j.contains("segmenter")) {
    v.segmenter = enum_field(j, "segmenter", where, [](const std::string& t) { return kSegmenterNames.parse(t); });
  }
  if (j.contains("detect_then_track")) v.detect_then_track = boolean(j, "detect_then_track", where);
  if (j.contains("max_detection_age_s")) v.max_detection_age_s = number(j, "max_detection_age_s", where);
  if (!(v.max_detection_age_s > 0.0)) fail(where, "max_detection_age_s must be positive");
  if (j.contains("target_class")) v.target.class_name = text(j, "target_class", where);
  if (j.contains("target_policy")) v.target.policy = enum_field(j, "target_policy", where, target_policy_from_string);
  if (j.contains("max_frame_age_s")) v.max_frame_age_s = number(j, "max_frame_age_s", where);
  if (!(v.max_frame_age_s > 0.0)) fail(where, "max_frame_age_s must be positive");
  if (j.contains("max_capture_lead_s")) v.max_capture_lead_s = number(j, "max_capture_lead_s", where);
  if (!(v.max_capture_lead_s >= 0.0)) fail(where, "max_capture_lead_s must not be negative");
  if (j.contains("pose_at_capture")) {
    v.pose_at_capture =
        enum_field(j, "pose_at_capture", where, [](const std::string& t) { return kPoseAtCaptureNames.parse(t); });
  }
  if (j.contains("smoothing")) read_smoothing(j["smoothing"], v.smoothing, where + ": smoothing");
  if (j.contains("workspace")) read_workspace(j["workspace"], v.workspace, where + ": workspace");
  if (j.contains("security")) read_security(j["security"], v.security, where + ": security");
  if (j.contains("yolox")) read_yolox(j["yolox"], v.yolox, where + ": yolox");
  return v;
}

VisionSettings load_vision_settings(const std::string& path) {
  return vision_settings_from_json(read_json_file(path), path);
}

json to_json(const VisionSettings& v) {
  const SmoothingConfig& s = v.smoothing;
  return {{"segmenter", kSegmenterNames.name(v.segmenter)},
          {"detect_then_track", v.detect_then_track},
          {"max_detection_age_s", v.max_detection_age_s},
          {"target_class", v.target.class_name},
          {"target_policy", to_string(v.target.policy)},
          {"max_frame_age_s", v.max_frame_age_s},
          {"max_capture_lead_s", v.max_capture_lead_s},
          {"pose_at_capture", kPoseAtCaptureNames.name(v.pose_at_capture)},
          {"smoothing",
           {{"mode", kSmoothingNames.name(s.mode)},
            {"window", s.window},
            {"gate_m", s.gate_m},
            {"relock_after", s.relock_after},
            {"max_age_s", s.max_age_s}}},
          {"workspace",
           {{"min_m", {v.workspace.min_m.x(), v.workspace.min_m.y(), v.workspace.min_m.z()}},
            {"max_m", {v.workspace.max_m.x(), v.workspace.max_m.y(), v.workspace.max_m.z()}},
            {"max_tilt_rad", v.workspace.max_tilt_rad}}},
          {"security",
           {{"curve_key", v.security.curve_key},
            {"curve_clients", v.security.curve_clients},
            {"plain_frames", v.security.plain_frames},
            {"plain_bridge", v.security.plain_bridge}}},
          {"yolox",
           {{"model_path", v.yolox.model_path},
            {"input_size_px", v.yolox.input_size_px},
            {"score_threshold", v.yolox.score_threshold},
            {"nms_iou", v.yolox.nms_iou},
            {"threads", v.yolox.threads}}}};
}

}  // namespace swoop
