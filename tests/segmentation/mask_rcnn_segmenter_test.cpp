#include "segmentation/mask_rcnn_segmenter.h"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgproc.hpp>

#include "io/real_data.h"
#include "support/real_model.h"
#include "support/test_data.h"
#include "support/tiny_mask_rcnn.h"

namespace swoop {
namespace {

MaskRcnnConfig tiny_model(const std::string& name, int box_px = 32) {
  const auto dir = test::temp_dir(name);
  MaskRcnnConfig config;
  config.graph_path = (dir / "tiny.pbtxt").string();
  std::ofstream(config.graph_path) << test::tiny_mask_rcnn_graph(90, 43, box_px);
  return config;
}

// A grey 64x64 image with a red 16x16 square in the middle (BGR).
cv::Mat red_square(cv::Mat* truth = nullptr, int side = 64) {
  cv::Mat image(side, side, CV_8UC3, cv::Scalar(20, 20, 20));
  const cv::Rect square(side / 2 - side / 8, side / 2 - side / 8, side / 4, side / 4);
  image(square).setTo(cv::Scalar(0, 0, 255));
  if (truth) {
    *truth = cv::Mat::zeros(image.size(), CV_8UC1);
    (*truth)(square).setTo(255);
  }
  return image;
}

TEST(MaskRcnn, TinyModelDetectsTheRedSquareAsABottle) {
  const MaskRcnnSegmenter segmenter(tiny_model("maskrcnn_detect"));
  cv::Mat truth;
  const auto instances = segmenter.segment(red_square(&truth));
  ASSERT_EQ(instances.size(), 1u);
  const Instance& bottle = instances[0];
  EXPECT_EQ(bottle.class_id, 43);
  EXPECT_EQ(bottle.class_name, "bottle");
  // mean(R - G) = 255 / 16 over the image, times 0.048.
  EXPECT_NEAR(bottle.score, 0.048 * 255.0 / 16.0, 1e-3);
  // The mask is the red part of the 32x32 prior box, resized from 15x15 and thresholded.
  EXPECT_GT(mask_iou(bottle.mask, truth), 0.7);
  EXPECT_EQ(bottle.box_px, cv::boundingRect(bottle.mask));
  EXPECT_TRUE(bottle.box_px.x >= 16 && bottle.box_px.br().x <= 48);
}

TEST(MaskRcnn, BoxesScaleFromTheNetworkInputToTheFrame) {
  MaskRcnnConfig config = tiny_model("maskrcnn_scale", 32);
  config.input_width_px = 64;
  config.input_height_px = 64;
  cv::Mat truth;
  const cv::Mat large = red_square(&truth, 128);  // the network sees it at 64x64
  const auto instances = MaskRcnnSegmenter(config).segment(large);
  ASSERT_EQ(instances.size(), 1u);
  EXPECT_EQ(instances[0].mask.size(), large.size());
  EXPECT_GT(mask_iou(instances[0].mask, truth), 0.7);
}

TEST(MaskRcnn, ScoreAndMaskThresholdsFilter) {
  MaskRcnnConfig config = tiny_model("maskrcnn_threshold");
  const cv::Mat grey(64, 64, CV_8UC3, cv::Scalar(20, 20, 20));
  EXPECT_TRUE(MaskRcnnSegmenter(config).segment(grey).empty());  // score 0
  config.score_threshold = 0.8f;                                 // the square scores 0.765
  EXPECT_TRUE(MaskRcnnSegmenter(config).segment(red_square()).empty());
  config.score_threshold = 0.7f;
  EXPECT_EQ(MaskRcnnSegmenter(config).segment(red_square()).size(), 1u);
  config.mask_threshold = 1.0f;  // a sigmoid never exceeds 1
  EXPECT_TRUE(MaskRcnnSegmenter(config).segment(red_square()).empty());
}

TEST(MaskRcnn, LoadingAndInputErrorsAreNamed) {
  MaskRcnnConfig missing;
  missing.graph_path = "/nonexistent/graph.pbtxt";
  EXPECT_EQ(test::error_code_of([&] { MaskRcnnSegmenter{missing}; }), ErrorCode::file_not_found);
  MaskRcnnConfig broken = tiny_model("maskrcnn_broken");
  std::ofstream(broken.graph_path, std::ios::trunc) << "node { name: \"x\" op: ";
  EXPECT_EQ(test::error_code_of([&] { MaskRcnnSegmenter{broken}; }), ErrorCode::unsupported_format);
  MaskRcnnConfig compute = tiny_model("maskrcnn_compute");
  compute.compute = "tpu";
  EXPECT_EQ(test::error_code_of([&] { MaskRcnnSegmenter{compute}; }), ErrorCode::invalid_config);
  MaskRcnnConfig threshold = tiny_model("maskrcnn_thresholds");
  threshold.score_threshold = 1.5f;
  EXPECT_EQ(test::error_code_of([&] { MaskRcnnSegmenter{threshold}; }), ErrorCode::invalid_config);
  const MaskRcnnSegmenter segmenter(tiny_model("maskrcnn_input"));
  EXPECT_EQ(test::error_code_of([&] { segmenter.segment(cv::Mat::zeros(8, 8, CV_16UC1)); }),
            ErrorCode::invalid_argument);
}

TEST(MaskRcnn, LabelsAreTheZeroBasedCoco90List) {
  const auto& labels = coco90_labels();
  ASSERT_EQ(labels.size(), 90u);
  EXPECT_EQ(labels[0], "person");
  EXPECT_EQ(labels[43], "bottle");
  EXPECT_EQ(labels[87], "teddy bear");
}

TEST(MaskRcnn, MedianDepthOfEachInstance) {
  Instance inst;
  inst.mask = cv::Mat::zeros(4, 4, CV_8UC1);
  inst.mask(cv::Rect(0, 0, 2, 2)).setTo(255);
  inst.box_px = cv::Rect(0, 0, 2, 2);
  std::vector<Instance> instances{inst};
  cv::Mat depth = (cv::Mat_<std::uint16_t>(4, 4) << 1000, 1200, 0, 0, 1100, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0);
  assign_median_depth(instances, depth, 0.001);
  EXPECT_DOUBLE_EQ(instances[0].median_depth_m, 1.1);
}

// The real model, when a user has put it where docs/perception.md says.
TEST(MaskRcnn, RealModelFindsTheMustardBottle) {
  const std::string dir = test::model_dir();
  MaskRcnnConfig config;
  config.weights_path = dir + "/mask_rcnn_inception_v2_coco_2018_01_28/frozen_inference_graph.pb";
  config.graph_path = dir + "/mask_rcnn_inception_v2_coco_2018_01_28.pbtxt";
  if (!std::filesystem::exists(config.weights_path) || !std::filesystem::exists(config.graph_path)) {
    GTEST_SKIP() << "Mask R-CNN model not found at " << config.weights_path << " and " << config.graph_path;
  }
  SWOOP_SKIP_WITHOUT_DATA();
  const MaskRcnnSegmenter segmenter(config);
  test::expect_finds_the_mustard_bottle([&](const cv::Mat& colour) { return segmenter.segment(colour); });
}

}  // namespace
}  // namespace swoop
