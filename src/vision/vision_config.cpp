#include "vision/vision_config.h"

#include "io/json_config.h"

namespace swoop {

namespace {

// The "vision" section spans the target selection, the serving policy and the links' keys.
const ConfigTable<SwoopConfig>& vision_fields() {
  static const ConfigTable<SwoopConfig> table = [] {
    ConfigTable<SwoopConfig> t;
    t.value(
         "target_class", "", "plan on an instance of this class (a COCO name for the networks; empty: any)",
         [](auto& c) -> auto& { return c.target.class_name; })
        .choice(
            "target_policy", kTargetPolicyNames, "which instance is the target",
            [](auto& c) -> auto& { return c.target.policy; })
        .section(
            "target_rules", target_rules_fields(), "which instances may be the target at all: objects to grasp",
            [](auto& c) -> auto& { return c.target.rules; })
        .value(
            "max_frame_age_s", "s", "an older frame (since capture) is never used",
            [](auto& c) -> auto& { return c.serving.max_frame_age_s; }, Bound::positive)
        .value(
            "max_capture_lead_s", "s", "a frame stamped further ahead of this machine's clock is refused",
            [](auto& c) -> auto& { return c.serving.max_capture_lead_s; }, Bound::non_negative)
        .value(
            "max_pose_gap_s", "s", "no bridge pose this close to a frame's capture time: no target",
            [](auto& c) -> auto& { return c.serving.max_pose_gap_s; }, Bound::positive)
        .choice(
            "pose_at_capture", kPoseAtCaptureNames,
            "interpolate: wait for the bridge's next pose; extrapolate: plan at once from the newest two",
            [](auto& c) -> auto& { return c.serving.pose_at_capture; })
        .value(
            "age_from_receipt", "", "a frame's age counts from its receipt (a camera clock not synchronised)",
            [](auto& c) -> auto& { return c.serving.age_from_receipt; })
        .section(
            "smoothing", smoothing_fields(), "what is sent from the recent targets",
            [](auto& c) -> auto& { return c.serving.smoothing; })
        .section(
            "workspace", workspace_fields(), "where the drone and its targets can be",
            [](auto& c) -> auto& { return c.serving.workspace; })
        .section(
            "security", link_keys_fields(), "CurveZMQ on the frame and bridge links",
            [](auto& c) -> auto& { return c.security; });
    return t;
  }();
  return table;
}

}  // namespace

const ConfigTable<SwoopConfig>& swoop_config_fields() {
  static const ConfigTable<SwoopConfig> table = [] {
    ConfigTable<SwoopConfig> t;
    t.section(
         "cloud", cloud_stage_fields(), "the object's cloud: depth range, down-sampling, outlier removal",
         [](auto& c) -> auto& { return c.planner.cloud; })
        .section(
            "grasp", grasp_fields(), "the geometric grasp planner", [](auto& c) -> auto& { return c.planner.grasp; })
        .section(
            "mounting", mounting_fields(), "the camera on the drone (T_body_camera)",
            [](auto& c) -> auto& { return c.planner.mounting; })
        .section(
            "pose_convention", pose_convention_fields(), "how the bridge's pose becomes T_world_body",
            [](auto& c) -> auto& { return c.planner.pose_convention; })
        .section(
            "segmentation", segmenter_fields(), "instance segmentation",
            [](auto& c) -> auto& { return c.segmentation; })
        .section(
            "vision", vision_fields(), "the vision server: target, freshness, smoothing, workspace, keys",
            [](auto& c) -> auto& { return c; });
    return t;
  }();
  return table;
}

SwoopConfig swoop_config_from_json(const nlohmann::json& file, const std::string& source, SwoopConfig base) {
  swoop_config_fields().read(file, base, source);
  return base;
}

SwoopConfig load_swoop_config(const std::string& path) { return swoop_config_from_json(read_json_file(path), path); }

nlohmann::json to_json(const SwoopConfig& config) { return swoop_config_fields().to_json(config); }

std::string described_config(const SwoopConfig& config) {
  return commented_json(swoop_config_fields().describe(config));
}

SegmenterConfig segmenter_config(const SwoopConfig& config) {
  SegmenterConfig s = config.segmentation;
  s.geometric.depth_range = config.planner.cloud.depth_range;
  return s;
}

PerceptionConfig perception_config(const SwoopConfig& config) {
  return {segmenter_config(config), config.target, config.planner};
}

}  // namespace swoop
