#pragma once
// GraspPlan as JSON: what `swoop plan` prints and what later stages log.

#include <nlohmann/json.hpp>

#include "grasp/grasp_plan.h"

namespace swoop {

nlohmann::json to_json(const GraspPlan& plan);
nlohmann::json to_json(const PrincipalAxes& axes);

}  // namespace swoop
