// The workspace box and tilt against hand-computed poses and targets, and its configuration.

#include "vision/workspace.h"

#include <gtest/gtest.h>

#include "support/test_data.h"
#include "vision/vision_config.h"

namespace swoop {
namespace {

TEST(Workspace, PosesAndTargetsOutsideTheBoxOrTiltedPastTheLimitAreRefused) {
  Workspace w;
  w.min_m = {-5.0, -5.0, 0.0};
  w.max_m = {5.0, 5.0, 3.0};
  w.max_tilt_rad = 0.5;
  EXPECT_FALSE(w.refuses(DronePose{{1.0, -2.0, 1.5}, {0.4, -0.4, 3.0}}).has_value());  // yaw is free
  EXPECT_FALSE(w.refuses(DronePose{{5.0, -5.0, 0.0}, {}}).has_value());                // the faces belong to it
  EXPECT_TRUE(w.refuses(DronePose{{3e38, 0.0, 1.0}, {}}).has_value());
  EXPECT_TRUE(w.refuses(DronePose{{0.0, 0.0, -0.01}, {}}).has_value());
  const auto tilted = w.refuses(DronePose{{0.0, 0.0, 1.0}, {0.0, -0.6, 0.0}});
  ASSERT_TRUE(tilted.has_value());
  EXPECT_NE(tilted->find("tilted 0.6"), std::string::npos) << *tilted;
  const auto far = w.refuses(Position<WorldFrame>{{0.0, 6.0, 1.0}});
  ASSERT_TRUE(far.has_value());
  EXPECT_NE(far->find("target (0, 6, 1) m lies outside the workspace (-5, -5, 0) .. (5, 5, 3) m"), std::string::npos)
      << *far;
  EXPECT_FALSE(w.refuses(Position<WorldFrame>{{0.0, 4.0, 1.0}}).has_value());
}

TEST(Workspace, ReadFromTheVisionSectionAndChecked) {
  const auto settings = swoop_config_from_json(
      nlohmann::json::parse(R"({"vision": {"workspace": {"min_m": [-2, -2, 0], "max_m": [2, 2, 2.5]}}})"), "test");
  EXPECT_DOUBLE_EQ(settings.serving.workspace.max_m.z(), 2.5);
  EXPECT_DOUBLE_EQ(settings.serving.workspace.max_tilt_rad, Workspace{}.max_tilt_rad);
  std::string message;
  EXPECT_EQ(test::error_code_of(
                [] {
                  swoop_config_from_json(
                      nlohmann::json::parse(R"({"vision": {"workspace": {"min_m": [0, 0, 0], "max_m": [1, 1, 0]}}})"),
                      "test");
                },
                &message),
            ErrorCode::invalid_config);
  EXPECT_NE(message.find("min_m must lie below max_m"), std::string::npos) << message;
}

}  // namespace
}  // namespace swoop
