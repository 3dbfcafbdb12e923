#pragma once
// A planned frame and a reply as JSON, for people and viewers: the recording's
// /swoop/plan channel and the live view's status. Units in the key names.

#include <nlohmann/json.hpp>

#include "vision/reply.h"

namespace swoop {

// JSON Schema of plan_json's objects ("swoop.Plan").
extern const char kPlanJsonSchema[];

// sequence, target (bool), then x_m, y_m, z_m, yaw_deg, label, confidence, or the reason there is none;
// stage_ms: the stages up to the plan (latency.h), in ms.
nlohmann::json plan_json(const PlannedFrame& p);
// kind, frame, reason when there is one, x_m, y_m, z_m (as sent) and yaw_deg when it carries a target.
nlohmann::json reply_json(const Reply& r);

}  // namespace swoop
