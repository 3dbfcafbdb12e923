#include "vision/vision_config.h"

#include <gtest/gtest.h>

#include "support/test_data.h"

namespace swoop {
namespace {

TEST(VisionConfig, ShippedDefaultFileIsTheBuiltInDefault) {
  EXPECT_EQ(to_json(load_vision_settings(SWOOP_SOURCE_DIR "/config/default.json")), to_json(VisionSettings{}));
}

TEST(VisionConfig, SectionOverridesWhatItNames) {
  const auto v = vision_settings_from_json(nlohmann::json::parse(R"({"vision": {"target_class": "teddy bear",
      "segmenter": "maskrcnn", "pose_at_capture": "extrapolate", "smoothing": {"mode": "mean_of_last", "window": 5}}})"),
                                           "test");
  EXPECT_EQ(v.target.class_name, "teddy bear");
  EXPECT_EQ(v.segmenter, SegmenterKind::maskrcnn);
  EXPECT_EQ(v.pose_at_capture, PoseAtCapture::extrapolate);
  EXPECT_EQ(v.smoothing.mode, SmoothingMode::mean_of_last);
  EXPECT_EQ(v.smoothing.window, 5u);
  EXPECT_DOUBLE_EQ(v.max_frame_age_s, 0.5);
}

TEST(VisionConfig, YoloxSectionSetsTheDetector) {
  const auto v = vision_settings_from_json(nlohmann::json::parse(R"({"vision": {"segmenter": "yolox",
      "yolox": {"model_path": "/m/yolox_s.onnx", "input_size_px": 640, "score_threshold": 0.5, "threads": 2}}})"),
                                           "test");
  EXPECT_EQ(v.segmenter, SegmenterKind::yolox);
  EXPECT_EQ(v.yolox.model_path, "/m/yolox_s.onnx");
  EXPECT_EQ(v.yolox.input_size_px, 640);
  EXPECT_FLOAT_EQ(v.yolox.score_threshold, 0.5f);
  EXPECT_FLOAT_EQ(v.yolox.nms_iou, 0.45f);
  EXPECT_EQ(v.yolox.threads, 2);
}

TEST(VisionConfig, MisspeltOrInvalidFieldsAreErrors) {
  for (const char* bad :
       {R"({"vision": {"target_clas": "bottle"}})", R"({"vision": {"segmenter": "yolo"}})",
        R"({"vision": {"max_frame_age_s": 0}})", R"({"vision": {"smoothing": {"window": 0}}})",
        R"({"vision": {"smoothing": {"mode": "kalman"}}})", R"({"vision": {"pose_at_capture": "predict"}})",
        R"({"vision": {"yolox": {"input": 416}}})", R"({"vision": {"yolox": {"input_size_px": 400}}})",
        R"({"vision": {"yolox": {"nms_iou": 2}}})", R"({"vision": {"yolox": {"threads": -1}}})"}) {
    EXPECT_EQ(test::error_code_of([&] { vision_settings_from_json(nlohmann::json::parse(bad), "test"); }),
              ErrorCode::invalid_config)
        << bad;
  }
}

}  // namespace
}  // namespace swoop
