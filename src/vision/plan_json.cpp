#include "vision/plan_json.h"

namespace swoop {

const char kPlanJsonSchema[] = R"({"title": "swoop.Plan", "type": "object", "properties": {
  "sequence": {"type": "integer"}, "target": {"type": "boolean"}, "reason": {"type": "string"},
  "x_m": {"type": "number"}, "y_m": {"type": "number"}, "z_m": {"type": "number"}, "yaw_deg": {"type": "number"},
  "label": {"type": "string"}, "confidence": {"type": "number"}, "stage_ms": {"type": "object"}}})";

namespace {

void put_position(nlohmann::json& j, const Position<WorldFrame>& p) {
  j.update({{"x_m", p.metres.x()}, {"y_m", p.metres.y()}, {"z_m", p.metres.z()}});
}

}  // namespace

nlohmann::json plan_json(const PlannedFrame& p) {
  nlohmann::json j{{"sequence", p.timeline.sequence}, {"target", p.target_world.has_value()}};
  if (p.target_world) {
    put_position(j, *p.target_world);
    j.update({{"yaw_deg", p.yaw_deg}, {"label", p.label}, {"confidence", p.confidence}});
  } else {
    j["reason"] = p.reason;
  }
  // Up to the plan: the reply comes later, on the bridge's clock.
  const auto stages = p.timeline.stage_ms();
  nlohmann::json ms;
  for (auto s : {LatencyStage::encode, LatencyStage::transit, LatencyStage::decode, LatencyStage::wait,
                 LatencyStage::segment, LatencyStage::plan}) {
    ms[std::string(kLatencyStageNames.name(s))] = stages[static_cast<std::size_t>(s)];
  }
  j["stage_ms"] = ms;
  return j;
}

nlohmann::json reply_json(const Reply& r) {
  nlohmann::json j{{"kind", std::string(kReplyKindNames.name(r.kind))}, {"frame", r.frame_sequence}};
  if (!r.reason.empty()) j["reason"] = r.reason;
  if (r.sent) {
    put_position(j, *r.sent);
    j["yaw_deg"] = r.yaw_deg;
  }
  return j;
}

}  // namespace swoop
