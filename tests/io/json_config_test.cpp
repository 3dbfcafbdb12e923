#include "io/json_config.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "support/test_data.h"

namespace swoop {
namespace {

std::string write(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
  const auto path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(IntrinsicsJson, Open3DLayoutIsColumnMajor) {
  const auto k = intrinsics_from_json(nlohmann::json::parse(R"({"width": 640, "height": 480,
      "intrinsic_matrix": [622.4, 0, 0, 0, 622.5, 0, 315.7, 250.8, 1]})"),
                                      "test");
  EXPECT_EQ(k.width_px, 640);
  EXPECT_DOUBLE_EQ(k.fx_px, 622.4);
  EXPECT_DOUBLE_EQ(k.fy_px, 622.5);
  EXPECT_DOUBLE_EQ(k.cx_px, 315.7);
  EXPECT_DOUBLE_EQ(k.cy_px, 250.8);
  EXPECT_EQ(k.distortion, Distortion::none);
}

TEST(IntrinsicsJson, NamedLayoutWithDistortionRoundTrips) {
  const CameraIntrinsics d455 = d455_color_640x480();
  const CameraIntrinsics back = intrinsics_from_json(to_json(d455), "test");
  EXPECT_EQ(back.distortion, Distortion::inverse_brown_conrady);
  EXPECT_EQ(back.coeffs, d455.coeffs);
  EXPECT_DOUBLE_EQ(back.cy_px, d455.cy_px);
  const auto rs =
      intrinsics_from_json(nlohmann::json::parse(R"({"width": 4, "height": 3, "fx": 1, "fy": 1, "ppx": 2, "ppy": 1.5,
                                "depth_scale": 0.0001, "model": "brown_conrady"})"),
                           "test");
  EXPECT_DOUBLE_EQ(rs.cx_px, 2.0);
  EXPECT_DOUBLE_EQ(rs.depth_scale_m_per_unit, 0.0001);
  EXPECT_EQ(rs.distortion, Distortion::brown_conrady);
}

TEST(IntrinsicsJson, RealFilesOfBothLayouts) {
  SWOOP_SKIP_WITHOUT_DATA();
  const auto graspnet = load_intrinsics(test::data_dir() + "/rgbd_6dof_graspnet/intrinsics.json");
  EXPECT_NEAR(graspnet.fx_px, 616.365, 1e-3);
  EXPECT_DOUBLE_EQ(graspnet.depth_scale_m_per_unit, 0.001);
  const auto annotator = load_intrinsics(test::data_dir() + "/rgbd_realsense_annotator/realsense_intrinsic.json");
  EXPECT_NEAR(annotator.cx_px, 315.746, 1e-3);
  EXPECT_NEAR(annotator.cy_px, 250.804, 1e-3);
}

TEST(IntrinsicsJson, BadFilesGiveNamedErrors) {
  const auto dir = test::temp_dir("intrinsics");
  std::string message;
  EXPECT_EQ(test::error_code_of([&] { load_intrinsics((dir / "absent.json").string()); }), ErrorCode::file_not_found);
  const auto broken = write(dir, "broken.json", R"({"width": 640, "height": )");
  EXPECT_EQ(test::error_code_of([&] { load_intrinsics(broken); }, &message), ErrorCode::malformed_json);
  EXPECT_NE(message.find("broken.json"), std::string::npos);
  const auto huge = write(dir, "huge.json", R"({"width": 1e999})");
  EXPECT_EQ(test::error_code_of([&] { load_intrinsics(huge); }), ErrorCode::malformed_json);
  const auto missing = write(dir, "missing.json", R"({"width": 640, "height": 480, "fx": 500})");
  EXPECT_EQ(test::error_code_of([&] { load_intrinsics(missing); }, &message), ErrorCode::invalid_config);
  EXPECT_NE(message.find("'fy'"), std::string::npos);
  const auto negative =
      write(dir, "negative.json", R"({"width": 640, "height": 480, "fx": -5, "fy": 5, "cx": 1, "cy": 1})");
  EXPECT_EQ(test::error_code_of([&] { load_intrinsics(negative); }), ErrorCode::invalid_config);
  const auto text = write(dir, "text.json", R"({"width": "640", "height": 480, "fx": 5, "fy": 5, "cx": 1, "cy": 1})");
  EXPECT_EQ(test::error_code_of([&] { load_intrinsics(text); }), ErrorCode::invalid_config);
  EXPECT_EQ(test::error_code_of([&] { intrinsics_from_json(nlohmann::json::array(), "x"); }),
            ErrorCode::invalid_config);
}

// YCB-Video's files name the depth scale "depth_png_scale" (units per metre): read silently, the depth would be
// taken as millimetres. Every key must be one swoop knows.
TEST(IntrinsicsJson, UnknownKeysAreRefusedWithTheKeyNamed) {
  std::string message;
  EXPECT_EQ(test::error_code_of(
                [&] {
                  intrinsics_from_json(nlohmann::json::parse(R"({"width": 640, "height": 480, "fx": 1066.778,
                      "fy": 1067.487, "cx": 312.99, "cy": 241.31, "depth_png_scale": 10000})"),
                                       "ycb.json");
                },
                &message),
            ErrorCode::invalid_config);
  EXPECT_NE(message.find("ycb.json: unknown key 'depth_png_scale'"), std::string::npos) << message;
  EXPECT_EQ(test::error_code_of([] {
              intrinsics_from_json(nlohmann::json::parse(R"({"width": 4, "height": 3, "fx": 1, "fy": 1, "cx": 2,
                  "cy": 1.5, "note": 7})"),
                                   "x");
            }),
            ErrorCode::invalid_config);  // a note is text
}

// 6-DoF GraspNet writes K row-major beside the named fields; alone it is read, beside them it must agree.
TEST(IntrinsicsJson, RowMajorKIsReadAndCheckedAgainstTheNamedFields) {
  const auto k = intrinsics_from_json(nlohmann::json::parse(R"({"width": 640, "height": 480,
      "K_row_major": [600, 0, 320, 0, 601, 240, 0, 0, 1], "note": "from the npy"})"),
                                      "k.json");
  EXPECT_DOUBLE_EQ(k.fx_px, 600);
  EXPECT_DOUBLE_EQ(k.fy_px, 601);
  EXPECT_DOUBLE_EQ(k.cx_px, 320);
  EXPECT_DOUBLE_EQ(k.cy_px, 240);
  std::string message;
  EXPECT_EQ(test::error_code_of(
                [&] {
                  intrinsics_from_json(nlohmann::json::parse(R"({"width": 640, "height": 480, "fx": 600, "fy": 601,
                      "cx": 320, "cy": 240, "K_row_major": [600, 0, 240, 0, 601, 320, 0, 0, 1]})"),
                                       "k.json");
                },
                &message),
            ErrorCode::invalid_config);
  EXPECT_NE(message.find("disagrees"), std::string::npos) << message;
}

TEST(PoseJson, ReadsTheBridgeFields) {
  const DronePose pose = pose_from_json(
      nlohmann::json::parse(R"({"x": 1, "y": -2, "z": 0.5, "roll": 0.1, "pitch": -0.2, "yaw": 3})"), "pose");
  EXPECT_EQ(pose.position_m, Eigen::Vector3d(1, -2, 0.5));
  EXPECT_DOUBLE_EQ(pose.attitude.pitch_rad, -0.2);
  EXPECT_EQ(test::error_code_of([] { pose_from_json(nlohmann::json::parse(R"({"x": 1})"), "pose"); }),
            ErrorCode::invalid_config);
}

}  // namespace
}  // namespace swoop
