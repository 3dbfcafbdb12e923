#include "segmentation/detect_then_track.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <thread>

#include "segmentation/target_rules.h"
#include "sim/synthetic_scene.h"
#include "support/test_data.h"
#include "support/tiny_yolox.h"

namespace swoop {
namespace {

// A tiny YOLOX model that always sees a bottle at `box` of a 640 x 480 frame.
YoloxConfig tiny_detector_of(const cv::Rect& box, const std::string& name) {
  YoloxConfig c;
  c.model_path = (test::temp_dir(name) / "tiny_yolox.onnx").string();
  c.input_size_px = 64;
  test::write_tiny_yolox_seeing(c.model_path, box.x, box.y, box.width, box.height);
  return c;
}

// Segments the frame until a detection labels it (the detector's thread takes a few frames' time), at most
// `tries` frames 20 ms apart.
std::vector<Instance> until_labelled(Segmenter& s, const SyntheticFrame& f, int tries = 250) {
  for (int i = 0; i < tries; ++i) {
    auto instances = s.segment(f.color_bgr, f.depth, f.intrinsics);
    if (s.detection_use().detect_ms >= 0.0) return instances;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ADD_FAILURE() << "no detection labelled a frame: " << s.detection_use().note;
  return {};
}

TEST(DetectThenTrack, FirstFramesAreClustersOnlyThenTheDetectionLabelsThem) {
  const SyntheticFrame f = render_bottle_scene();
  DetectThenTrack segmenter(tiny_detector_of(cv::boundingRect(f.mask), "dtt_label"), {}, {}, {}, 5.0);
  const auto first = segmenter.segment(f.color_bgr, f.depth, f.intrinsics);
  EXPECT_EQ(segmenter.detection_use().note, "no detection yet");
  EXPECT_FALSE(select_target(first, "bottle", TargetPolicy::highest_score));
  EXPECT_TRUE(select_target(first, "", TargetPolicy::highest_score));  // the cluster, size-labelled

  const auto labelled = until_labelled(segmenter, f);
  const auto bottle = select_target(labelled, "bottle", TargetPolicy::highest_score);
  ASSERT_TRUE(bottle);
  EXPECT_GT(mask_iou(labelled[*bottle].mask, f.mask), 0.85);
  EXPECT_GT(segmenter.detection_use().age_ms, 0.0);
  EXPECT_TRUE(segmenter.detection_use().note.empty());
}

TEST(DetectThenTrack, DetectionsOlderThanTheLimitLabelNothing) {
  const SyntheticFrame f = render_bottle_scene();
  DetectThenTrack segmenter(tiny_detector_of(cv::boundingRect(f.mask), "dtt_age"), {}, {}, {}, 0.001);
  for (int i = 0; i < 250 && segmenter.detection_use().note.find("older than") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const auto instances = segmenter.segment(f.color_bgr, f.depth, f.intrinsics);
    EXPECT_FALSE(select_target(instances, "bottle", TargetPolicy::highest_score));
  }
  EXPECT_NE(segmenter.detection_use().note.find("older than 1 ms"), std::string::npos)
      << segmenter.detection_use().note;
}

TEST(DetectThenTrack, OnlyForYoloxAndWithAPositiveAgeAndColour) {
  SegmenterConfig c;
  c.detect_then_track = true;
  EXPECT_EQ(test::error_code_of([&] { make_segmenter(c); }), ErrorCode::invalid_config);  // geometric
  c.kind = SegmenterKind::yolox;
  c.yolox = tiny_detector_of({0, 0, 64, 64}, "dtt_config");
  c.max_detection_age_s = 0.0;
  EXPECT_EQ(test::error_code_of([&] { make_segmenter(c); }), ErrorCode::invalid_config);
  c.max_detection_age_s = 0.5;
  const auto segmenter = make_segmenter(c);
  const SyntheticFrame f = render_bottle_scene();
  EXPECT_EQ(test::error_code_of([&] { segmenter->segment(cv::Mat(), f.depth, f.intrinsics); }),
            ErrorCode::invalid_argument);
  EXPECT_EQ(test::error_code_of([&] { segmenter->segment(cv::Mat(10, 10, CV_8UC3), f.depth, f.intrinsics); }),
            ErrorCode::size_mismatch);
}

}  // namespace
}  // namespace swoop
