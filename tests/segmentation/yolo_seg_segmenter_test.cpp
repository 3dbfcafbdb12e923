#include "segmentation/yolo_seg_segmenter.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "segmentation/segmenter.h"
#include "support/real_model.h"
#include "support/tiny_yolo_seg.h"

namespace swoop {
namespace {

// A 128 x 96 frame, black with a red block at x 40..72, y 32..80; letterboxed into 64 px it is x 20..36,
// y 24..48 (scale 0.5, 8 px bars above and below).
cv::Mat frame_with_red_block() {
  cv::Mat frame(96, 128, CV_8UC3, cv::Scalar(0, 0, 0));
  frame(cv::Rect(40, 32, 32, 48)).setTo(cv::Scalar(0, 0, 255));
  return frame;
}

std::string tiny_model(const std::string& name, float objectness = 0.9f) {
  const std::string path = (test::temp_dir(name) / "tiny_yolov5s_seg.onnx").string();
  test::write_tiny_yolo_seg(path, 64, {28, 36, 24, 34}, objectness);  // box x 16..40, y 19..53 (input px)
  return path;
}

YoloSegConfig config_for(const std::string& model) {
  YoloSegConfig c;
  c.model_path = model;
  c.input_size_px = 64;
  return c;
}

TEST(YoloSeg, LabelsAreCocosEighty) {
  ASSERT_EQ(coco80_labels().size(), 80u);
  EXPECT_EQ(coco80_labels()[0], "person");
  EXPECT_EQ(coco80_labels()[39], "bottle");
  EXPECT_EQ(coco80_labels()[77], "teddy bear");
}

TEST(YoloSeg, TinyModelFindsTheRedBlockWithItsBoxBackInFramePixels) {
  const YoloSegSegmenter segmenter(config_for(tiny_model("yolo_find")));
  const cv::Mat frame = frame_with_red_block();
  const auto instances = segmenter.segment(frame);
  ASSERT_EQ(instances.size(), 1u);
  const Instance& bottle = instances[0];
  EXPECT_EQ(bottle.class_name, "bottle");
  EXPECT_EQ(bottle.class_id, 39);
  EXPECT_NEAR(bottle.score, 0.9f * 0.95f, 1e-4);
  cv::Mat truth = cv::Mat::zeros(frame.size(), CV_8UC1);
  truth(cv::Rect(40, 32, 32, 48)).setTo(255);
  EXPECT_GT(mask_iou(bottle.mask, truth), 0.85);
  // The mask stays inside the detection box, mapped back through the letterbox: x 32..80, y 22..90.
  const cv::Rect box = cv::boundingRect(bottle.mask);
  EXPECT_GE(box.x, 32);
  EXPECT_LE(box.br().x, 80);
  EXPECT_GE(box.y, 22);
  EXPECT_LE(box.br().y, 90);
}

TEST(YoloSeg, ScoreThresholdFiltersAndTheFactoryBuildsIt) {
  YoloSegConfig weak = config_for(tiny_model("yolo_weak", 0.3f));  // 0.3 x 0.95 < 0.5
  EXPECT_TRUE(YoloSegSegmenter(weak).segment(frame_with_red_block()).empty());
  SegmenterConfig c;
  c.kind = SegmenterKind::yoloseg;
  c.yoloseg = config_for(tiny_model("yolo_factory"));
  const auto instances =
      make_segmenter(c)->segment(frame_with_red_block(), cv::Mat(96, 128, CV_16UC1, cv::Scalar(1500)),
                                 CameraIntrinsics{128, 96, 100, 100, 64, 48});
  ASSERT_EQ(instances.size(), 1u);
  EXPECT_NEAR(instances[0].median_depth_m, 1.5, 1e-9);
}

TEST(YoloSeg, MissingCorruptOrMisconfiguredModelsAreNamedErrors) {
  EXPECT_EQ(test::error_code_of([] { YoloSegSegmenter{config_for("/nonexistent.onnx")}; }), ErrorCode::file_not_found);
  const std::string junk = (test::temp_dir("yolo_junk") / "junk.onnx").string();
  std::ofstream(junk) << "not a model";
  EXPECT_EQ(test::error_code_of([&] { YoloSegSegmenter{config_for(junk)}; }), ErrorCode::unsupported_format);
  YoloSegConfig bad = config_for(tiny_model("yolo_bad"));
  bad.labels.resize(10);  // the outputs carry 80 classes
  EXPECT_EQ(test::error_code_of([&] { YoloSegSegmenter(bad).segment(frame_with_red_block()); }),
            ErrorCode::corrupt_payload);
  EXPECT_EQ(test::error_code_of(
                [&] { YoloSegSegmenter(config_for(tiny_model("yolo_gray"))).segment(cv::Mat(8, 8, CV_8UC1)); }),
            ErrorCode::invalid_argument);
  SegmenterConfig none;
  none.kind = SegmenterKind::yoloseg;
  EXPECT_EQ(test::error_code_of([&] { make_segmenter(none); }), ErrorCode::invalid_argument);
}

// The real export, when a user has put it where docs/perception.md says.
TEST(YoloSeg, RealModelFindsTheMustardBottle) {
  YoloSegConfig config;
  config.model_path = test::model_dir() + "/yolov5s-seg.onnx";
  if (!std::filesystem::exists(config.model_path))
    GTEST_SKIP() << "YOLOv5-seg model not found at " << config.model_path;
  SWOOP_SKIP_WITHOUT_DATA();
  const YoloSegSegmenter segmenter(config);
  test::expect_finds_the_mustard_bottle([&](const cv::Mat& colour) { return segmenter.segment(colour); });
}

}  // namespace
}  // namespace swoop
