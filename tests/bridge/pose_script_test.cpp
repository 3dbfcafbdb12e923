#include "bridge/pose_script.h"

#include <gtest/gtest.h>

#include <fstream>

#include "support/test_data.h"

namespace swoop {
namespace {

TEST(PoseScript, StraightPathInterpolatesAndHoldsTheEnd) {
  const PoseScript path = PoseScript::straight({{0, 0, 1}, {0, 0, 0}}, {{2, -1, 1}, {0, 0, 1}}, 4.0);
  EXPECT_EQ(path.at(1.0).position_m, Eigen::Vector3d(0.5, -0.25, 1.0));
  EXPECT_DOUBLE_EQ(path.at(2.0).attitude.yaw_rad, 0.5);
  EXPECT_EQ(path.at(10.0).position_m, Eigen::Vector3d(2, -1, 1));
}

TEST(PoseScript, CsvWithHeaderLoopsWhenAsked) {
  const std::string path = (test::temp_dir("poses") / "poses.csv").string();
  std::ofstream(path) << "time_s,x,y,z,roll,pitch,yaw\n0,0,0,1,0,0,0\n1,1,0,1,0,0,0\n2,1,1,1,0,0,0\n";
  PoseScript script = PoseScript::from_csv(path);
  EXPECT_EQ(script.at(1.5).position_m, Eigen::Vector3d(1, 0.5, 1));
  script.set_loop(true);
  EXPECT_EQ(script.at(2.5).position_m, Eigen::Vector3d(0.5, 0, 1));
}

TEST(PoseScript, BadFilesNameTheLine) {
  const auto dir = test::temp_dir("poses_bad");
  std::string message;
  std::ofstream(dir / "short.csv") << "0,0,0,1,0,0,0\n1,1,0,1\n";
  EXPECT_EQ(test::error_code_of([&] { PoseScript::from_csv((dir / "short.csv").string()); }, &message),
            ErrorCode::malformed_message);
  EXPECT_NE(message.find("short.csv:2"), std::string::npos) << message;
  std::ofstream(dir / "backwards.csv") << "1,0,0,1,0,0,0\n0,1,0,1,0,0,0\n";
  EXPECT_EQ(test::error_code_of([&] { PoseScript::from_csv((dir / "backwards.csv").string()); }),
            ErrorCode::malformed_message);
  std::ofstream(dir / "nan.csv") << "0,nan,0,1,0,0,0\n1,0,0,1,0,0,0\n";
  EXPECT_EQ(test::error_code_of([&] { PoseScript::from_csv((dir / "nan.csv").string()); }),
            ErrorCode::malformed_message);
  EXPECT_EQ(test::error_code_of([&] { PoseScript::from_csv((dir / "absent.csv").string()); }),
            ErrorCode::file_not_found);
}

}  // namespace
}  // namespace swoop
