// Tiles and the zoom: where their crops fall, how their boxes come back to the frame, how the passes merge
// (tests/vision/range_test.cpp: how far each finds a real bottle).

#include "segmentation/detection_passes.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "support/test_data.h"
#include "support/tiny_yolox.h"

namespace swoop {
namespace {

TEST(DetectionPasses, TilesCoverTheFrameOverlappingAndFlushWithItsBorders) {
  const auto tiles = tile_grid({640, 480}, 208, 0.25);
  ASSERT_EQ(tiles.size(), 12u);  // 4 across (0, 156, 312, 432), 3 down (0, 156, 272)
  EXPECT_EQ(tiles[0], cv::Rect(0, 0, 208, 208));
  EXPECT_EQ(tiles[3], cv::Rect(432, 0, 208, 208));
  EXPECT_EQ(tiles[11], cv::Rect(432, 272, 208, 208));
  cv::Mat covered = cv::Mat::zeros(480, 640, CV_8UC1);
  for (const cv::Rect& t : tiles) covered(t).setTo(255);
  EXPECT_EQ(cv::countNonZero(covered), 640 * 480);
  EXPECT_TRUE(tile_grid({200, 150}, 208, 0.25).empty());  // the frame is one tile: the whole-frame pass
}

TEST(DetectionPasses, TheZoomIsASquareAroundTheTargetInsideTheFrame) {
  DetectionPassesConfig c;
  EXPECT_EQ(zoom_crop({300, 200, 20, 40}, {640, 480}, c), cv::Rect(250, 160, 120, 120));  // 3 x 40
  EXPECT_EQ(zoom_crop({300, 200, 5, 8}, {640, 480}, c), cv::Rect(270, 172, 64, 64));      // at least 64
  EXPECT_EQ(zoom_crop({630, 470, 8, 8}, {640, 480}, c), cv::Rect(576, 416, 64, 64));      // inside the frame
  EXPECT_EQ(zoom_crop({0, 0, 400, 400}, {640, 480}, c), cv::Rect(0, 0, 480, 480));        // at most the frame
}

// The tiny YOLOX sees a bottle at input box (16..48, 8..40) of its 64 px input, whatever the image: on a 128 px
// crop (scale 0.5) that is crop pixels (32..96, 16..80), offset by the crop's corner.
YoloxConfig tiny(const std::string& name, const cv::Rect& input_box) {
  YoloxConfig c;
  c.model_path = (test::temp_dir(name) / "tiny_yolox.onnx").string();
  c.input_size_px = 64;
  test::write_tiny_yolox(c.model_path, 64, {test::tiny_yolox_row_for(input_box, 16, 39, 0.9f, 1.0)});
  return c;
}

TEST(DetectionPasses, ACropsBoxesComeBackInFramePixelsAndCutOnesAreDropped) {
  const YoloxDetector d(tiny("passes_crop", {16, 8, 32, 32}));
  const cv::Mat frame(480, 640, CV_8UC3, cv::Scalar(60, 90, 120));
  const auto inside = detect_in(d, frame, {200, 100, 128, 128});
  ASSERT_EQ(inside.size(), 1u);
  EXPECT_EQ(inside[0].box_px, cv::Rect(232, 116, 64, 64));
  const YoloxDetector edge(tiny("passes_cut", {0, 8, 32, 32}));  // at the crop's left edge: cut off
  EXPECT_TRUE(detect_in(edge, frame, {200, 100, 128, 128}).empty());
  EXPECT_EQ(detect_in(edge, frame, {0, 100, 128, 128}).size(), 1u);  // the frame's own edge: kept
}

TEST(DetectionPasses, MergingKeepsTheBestOfOverlappingBoxesPerClass) {
  const std::vector<Detection> passes = {{"bottle", 39, 0.5f, {100, 100, 40, 80}},
                                         {"bottle", 39, 0.8f, {102, 98, 40, 82}},    // the same, better
                                         {"bottle", 39, 0.6f, {110, 120, 20, 30}},   // inside the first
                                         {"cup", 41, 0.7f, {100, 100, 40, 80}},      // another class
                                         {"bottle", 39, 0.4f, {300, 100, 40, 80}}};  // elsewhere
  const auto merged = merge_passes(passes, 0.45f);
  ASSERT_EQ(merged.size(), 3u);
  EXPECT_FLOAT_EQ(merged[0].score, 0.8f);
  EXPECT_EQ(merged[1].class_name, "cup");
  EXPECT_EQ(merged[2].box_px.x, 300);
}

}  // namespace
}  // namespace swoop
