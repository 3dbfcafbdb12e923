#pragma once
// The planner's configuration as JSON: sections "cloud", "grasp", "mounting",
// "pose_convention", each optional and each field optional (defaults are the
// original system's); unknown keys are errors, so a misspelt parameter never
// silently keeps its default. Every failure is a swoop::Error naming the file.

#include <nlohmann/json.hpp>
#include <string>

#include "grasp/grasp_planner.h"

namespace swoop {

PlannerConfig planner_config_from_json(const nlohmann::json& j, const std::string& source);
PlannerConfig load_planner_config(const std::string& path);  // read_json_file's errors too
nlohmann::json to_json(const PlannerConfig& config);

}  // namespace swoop
