// The planner's configuration file: defaults, the shipped file, partial sections, misspelt keys.

#include "grasp/planner_config_json.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "io/json_config.h"
#include "support/test_data.h"

namespace swoop {
namespace {

TEST(PlannerConfigJson, DefaultsAreTheOriginalsAndRoundTrip) {
  const PlannerConfig defaults;
  EXPECT_DOUBLE_EQ(defaults.cloud.voxel_size_m, 0.01);
  EXPECT_EQ(defaults.cloud.radius_min_neighbours, 16);
  EXPECT_DOUBLE_EQ(defaults.cloud.radius_m, 0.05);
  EXPECT_DOUBLE_EQ(defaults.cloud.depth_range.max_m, 3.0);
  EXPECT_DOUBLE_EQ(defaults.grasp.slab_thickness_m, 0.025);
  const PlannerConfig back = planner_config_from_json(to_json(defaults), "test");
  EXPECT_EQ(to_json(back), to_json(defaults));
}

TEST(PlannerConfigJson, ShippedDefaultFileIsTheBuiltInDefault) {
  const PlannerConfig shipped = load_planner_config(SWOOP_SOURCE_DIR "/config/default.json");
  EXPECT_EQ(to_json(shipped), to_json(PlannerConfig{}));
}

TEST(PlannerConfigJson, SectionsOverrideOnlyWhatTheyName) {
  const auto config = planner_config_from_json(nlohmann::json::parse(R"({
      "cloud": {"voxel_size_m": 0.02, "filter_order": "radius_then_voxel"},
      "grasp": {"slab_thickness_m": 0.03, "contact_method": "original_farthest_pair"},
      "mounting": {"rotation_deg": [0, -45, 0], "axis_map": [[0,0,1],[1,0,0],[0,1,0]], "rotation_convention": "active"},
      "pose_convention": {"negate_pitch": false}})"),
                                               "test");
  EXPECT_DOUBLE_EQ(config.cloud.voxel_size_m, 0.02);
  EXPECT_EQ(config.cloud.radius_min_neighbours, 16);
  EXPECT_EQ(config.cloud.order, FilterOrder::radius_then_voxel);
  EXPECT_EQ(config.grasp.contact_method, ContactMethod::original_farthest_pair);
  EXPECT_NEAR(config.mounting.rotation.pitch_rad, -M_PI / 4, 1e-12);
  EXPECT_EQ(config.mounting.axis_map(2, 1), 1.0);
  EXPECT_EQ(config.mounting.convention, RotationConvention::active);
  EXPECT_FALSE(config.pose_convention.negate_pitch);
}

TEST(PlannerConfigJson, MisspeltOrInvalidParametersAreErrors) {
  std::string message;
  auto parse = [](const char* text) { planner_config_from_json(nlohmann::json::parse(text), "cfg.json"); };
  EXPECT_EQ(test::error_code_of([&] { parse(R"({"cloud": {"voxel_size": 0.02}})"); }, &message),
            ErrorCode::invalid_config);
  EXPECT_NE(message.find("voxel_size"), std::string::npos);
  EXPECT_EQ(test::error_code_of([&] { parse(R"({"clouds": {}})"); }), ErrorCode::invalid_config);
  EXPECT_EQ(test::error_code_of([&] { parse(R"({"cloud": {"voxel_size_m": -1}})"); }), ErrorCode::invalid_config);
  EXPECT_EQ(test::error_code_of([&] { parse(R"({"cloud": {"filter_order": "both"}})"); }), ErrorCode::invalid_config);
  EXPECT_EQ(test::error_code_of([&] { parse(R"({"grasp": {"min_points": 0}})"); }), ErrorCode::invalid_config);
  EXPECT_EQ(test::error_code_of([&] { parse(R"({"mounting": {"axis_map": [[1,1,0],[0,1,0],[0,0,1]]}})"); }),
            ErrorCode::invalid_config);
  EXPECT_EQ(test::error_code_of([&] { parse(R"({"mounting": {"translation_m": [1, 2]}})"); }),
            ErrorCode::invalid_config);
}

}  // namespace
}  // namespace swoop
