// The whole configuration: the shipped file is the described defaults, sections set only what they name, every
// setting is reachable, and misspelt or invalid ones are errors.

#include "vision/vision_config.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "io/json_config.h"
#include "support/test_data.h"

namespace swoop {
namespace {

SwoopConfig parse(const char* text) { return swoop_config_from_json(nlohmann::json::parse(text), "test"); }

TEST(SwoopConfig, DefaultsAreTheOriginals) {
  const SwoopConfig defaults;
  EXPECT_DOUBLE_EQ(defaults.planner.cloud.voxel_size_m, 0.01);
  EXPECT_EQ(defaults.planner.cloud.radius_min_neighbours, 16);
  EXPECT_DOUBLE_EQ(defaults.planner.cloud.radius_m, 0.05);
  EXPECT_DOUBLE_EQ(defaults.planner.cloud.depth_range.max_m, 3.0);
  EXPECT_DOUBLE_EQ(defaults.planner.grasp.slab_thickness_m, 0.025);
  EXPECT_EQ(defaults.serving.smoothing.window, 10u);
}

TEST(SwoopConfig, ShippedDefaultFileIsTheDescribedDefaults) {
  std::ifstream in(SWOOP_SOURCE_DIR "/config/default.json");
  std::stringstream shipped;
  shipped << in.rdbuf();
  EXPECT_EQ(shipped.str(), described_config(SwoopConfig{}))
      << "regenerate it: build/src/swoop config --defaults > config/default.json";
  EXPECT_EQ(to_json(load_swoop_config(SWOOP_SOURCE_DIR "/config/default.json")), to_json(SwoopConfig{}));
}

TEST(SwoopConfig, EverySettingWritesAndReadsBack) {
  const SwoopConfig changed = parse(R"({"cloud": {"voxel_size_m": 0.02}, "vision": {"max_pose_gap_s": 0.05,
      "smoothing": {"mode": "none"}}, "segmentation": {"compute": "opencl", "geometric": {"expected_length_m": 0.2}}})");
  EXPECT_EQ(to_json(swoop_config_from_json(to_json(changed), "back")), to_json(changed));
}

TEST(SwoopConfig, SectionsSetOnlyWhatTheyName) {
  const SwoopConfig c = parse(R"({
      "cloud": {"voxel_size_m": 0.02, "filter_order": "radius_then_voxel"},
      "grasp": {"slab_thickness_m": 0.03, "contact_method": "original_farthest_pair"},
      "mounting": {"rotation_deg": [0, -45, 0], "axis_map": [[0,0,1],[1,0,0],[0,1,0]], "rotation_convention": "active"},
      "pose_convention": {"negate_pitch": false},
      "segmentation": {"segmenter": "yolox", "yolox": {"model_path": "/m/yolox_s.onnx", "input_size_px": 640},
                       "geometric": {"expected_length_m": 0.2, "max_planes": 1}},
      "vision": {"target_class": "teddy bear", "pose_at_capture": "extrapolate", "max_pose_gap_s": 0.05,
                 "smoothing": {"mode": "mean_of_last", "window": 5}}})");
  EXPECT_DOUBLE_EQ(c.planner.cloud.voxel_size_m, 0.02);
  EXPECT_EQ(c.planner.cloud.radius_min_neighbours, 16);
  EXPECT_EQ(c.planner.cloud.order, FilterOrder::radius_then_voxel);
  EXPECT_EQ(c.planner.grasp.contact_method, ContactMethod::original_farthest_pair);
  EXPECT_NEAR(c.planner.mounting.rotation.pitch_rad, -M_PI / 4, 1e-12);
  EXPECT_EQ(c.planner.mounting.axis_map(2, 1), 1.0);
  EXPECT_EQ(c.planner.mounting.convention, RotationConvention::active);
  EXPECT_FALSE(c.planner.pose_convention.negate_pitch);
  EXPECT_EQ(c.segmentation.kind, SegmenterKind::yolox);
  EXPECT_EQ(c.segmentation.yolox.model_path, "/m/yolox_s.onnx");
  EXPECT_EQ(c.segmentation.yolox.input_size_px, 640);
  EXPECT_FLOAT_EQ(c.segmentation.yolox.nms_iou, 0.45f);
  EXPECT_DOUBLE_EQ(c.segmentation.geometric.expected_length_m, 0.2);
  EXPECT_EQ(c.segmentation.geometric.max_planes, 1);
  EXPECT_EQ(c.target.class_name, "teddy bear");
  EXPECT_EQ(c.serving.pose_at_capture, PoseAtCapture::extrapolate);
  EXPECT_DOUBLE_EQ(c.serving.max_pose_gap_s, 0.05);
  EXPECT_EQ(c.serving.smoothing.mode, SmoothingMode::mean_of_last);
  EXPECT_EQ(c.serving.smoothing.window, 5u);
  EXPECT_DOUBLE_EQ(c.serving.max_frame_age_s, 0.5);
}

TEST(SwoopConfig, SegmentersKeepTheDepthTheCloudKeeps) {
  const SwoopConfig c = parse(R"({"cloud": {"min_depth_m": 0.3, "max_depth_m": 2.0}})");
  EXPECT_DOUBLE_EQ(segmenter_config(c).geometric.depth_range.min_m, 0.3);
  EXPECT_DOUBLE_EQ(perception_config(c).segmenter.geometric.depth_range.max_m, 2.0);
}

TEST(SwoopConfig, EngineComputeAndLibraryAreEveryNetworks) {
  const SwoopConfig c = parse(
      R"({"segmentation": {"compute": "cuda", "engine": "opencv", "onnxruntime_library": "/gpu/libonnxruntime.so.1"}})");
  EXPECT_EQ(c.segmentation.yolox.network.compute, "cuda");
  EXPECT_EQ(c.segmentation.maskrcnn.compute, "cuda");
  EXPECT_EQ(c.segmentation.yoloseg.network.compute, "cuda");
  EXPECT_EQ(c.segmentation.yolox.network.engine, Engine::opencv);
  EXPECT_EQ(c.segmentation.yoloseg.network.engine, Engine::opencv);
  EXPECT_EQ(c.segmentation.yolox.network.onnxruntime_library, "/gpu/libonnxruntime.so.1");
  EXPECT_EQ(c.segmentation.yoloseg.network.onnxruntime_library, "/gpu/libonnxruntime.so.1");
  EXPECT_EQ(parse("{}").segmentation.yolox.network.engine, Engine::automatic);
  EXPECT_EQ(test::error_code_of([] { parse(R"({"segmentation": {"engine": "tensorrt"}})"); }),
            ErrorCode::invalid_config);
}

TEST(SwoopConfig, MisspeltOrInvalidSettingsAreErrors) {
  for (const char* bad : {R"({"clouds": {}})",
                          R"({"cloud": {"voxel_size": 0.02}})",
                          R"({"cloud": {"voxel_size_m": -1}})",
                          R"({"cloud": {"filter_order": "both"}})",
                          R"({"cloud": {"min_depth_m": 3, "max_depth_m": 1}})",
                          R"({"grasp": {"min_points": 0}})",
                          R"({"mounting": {"axis_map": [[1,1,0],[0,1,0],[0,0,1]]}})",
                          R"({"mounting": {"translation_m": [1, 2]}})",
                          R"({"vision": {"target_clas": "bottle"}})",
                          R"({"segmentation": {"segmenter": "yolo"}})",
                          R"({"vision": {"max_frame_age_s": 0}})",
                          R"({"vision": {"smoothing": {"window": 0}}})",
                          R"({"vision": {"smoothing": {"mode": "kalman"}}})",
                          R"({"vision": {"pose_at_capture": "predict"}})",
                          R"({"segmentation": {"yolox": {"input": 416}}})",
                          R"({"segmentation": {"yolox": {"input_size_px": 400}}})",
                          R"({"segmentation": {"yolox": {"nms_iou": 2}}})",
                          R"({"segmentation": {"yolox": {"threads": -1}}})",
                          R"({"segmentation": {"compute": "tpu"}})",
                          R"({"segmentation": {"geometric": {"depth_range": [0, 1]}}})",
                          R"({"segmentation": {"geometric": {"min_extent_m": 1, "max_extent_m": 0.5}}})",
                          R"({"vision": {"security": {"curve_key": "server.key_secret"}}})"}) {
    EXPECT_EQ(test::error_code_of([&] { parse(bad); }), ErrorCode::invalid_config) << bad;
  }
  std::string message;
  EXPECT_EQ(test::error_code_of([&] { parse(R"({"cloud": {"voxel_size": 0.02}})"); }, &message),
            ErrorCode::invalid_config);
  EXPECT_EQ(message, "test: cloud: unknown key 'voxel_size'");
}

}  // namespace
}  // namespace swoop
