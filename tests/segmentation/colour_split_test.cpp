// The colour split: cuts where colour and surface both change, never along a label or a picture on one surface.

#include "segmentation/colour_split.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "io/real_data.h"
#include "segmentation/segmenter.h"
#include "sim/renderer.h"
#include "sim/scene.h"
#include "sim/sensor_model.h"
#include "support/sim_views.h"
#include "support/test_data.h"

namespace swoop {
namespace {

// A bottle with a red label wrapped round its body (1 mm proud, 6 cm tall), seen from the side: strong colour
// edges round the label, one smooth surface across them.
TEST(ColourSplit, ALabelStaysWithItsBottle) {
  Scene s;
  s.objects.push_back(make_bottle({0, 0}, 0.0));
  s.objects.push_back(make_object("label", {30, 30, 220},
                                  {std::make_shared<Frustum>(Eigen::Vector2d(0, 0), 0.05, 0.11, 0.036, 0.036)}, 20000));
  RenderedFrame truth;
  T_world_camera camera;
  const SensedFrame sensed = test::seen_from(s, {0.8, 0.1}, truth, camera);
  const cv::Mat whole = truth.instance_mask(0) | truth.instance_mask(1);
  const GeometricSegmenter geometry(d455_color_640x480());
  const FrameGeometry frame = geometry.analyse(sensed.depth);
  const auto parts = colour_parts(whole, sensed.color_bgr, frame, geometry.rays(), {});
  EXPECT_EQ(parts.size(), 1u);
  const auto instances =
      make_segmenter(SegmenterConfig{})->segment(sensed.color_bgr, sensed.depth, d455_color_640x480());
  EXPECT_GE(best_mask_iou(instances, whole), 0.85);
}

// A box standing in front of a taller one of another colour, 4 cm apart in depth but joined through their
// contact: two objects.
TEST(ColourSplit, TwoObjectsOfDifferentColourMeetingAtAStepComeApart) {
  Scene s;
  s.objects.push_back(make_object("front", {40, 180, 40},
                                  {std::make_shared<Box>(Eigen::Vector3d(0, 0, 0.05), Eigen::Vector3d(0.06, 0.1, 0.1))},
                                  20000));
  s.objects.push_back(
      make_object("back", {180, 40, 40},
                  {std::make_shared<Box>(Eigen::Vector3d(0.06, 0, 0.08), Eigen::Vector3d(0.06, 0.1, 0.16))}, 20000));
  RenderedFrame truth;
  T_world_camera camera;
  const SensedFrame sensed = test::seen_from(s, {0.9, 0.0}, truth, camera);
  SegmenterConfig without;
  without.colour_split.enabled = false;
  const CameraIntrinsics k = d455_color_640x480();
  const auto depth_only = make_segmenter(without)->segment(sensed.color_bgr, sensed.depth, k);
  const auto split = make_segmenter(SegmenterConfig{})->segment(sensed.color_bgr, sensed.depth, k);
  for (std::size_t i = 0; i < 2; ++i) {
    std::printf("  %s: IoU %.2f depth alone, %.2f with the colour split\n", s.objects[i].class_name.c_str(),
                best_mask_iou(depth_only, truth.instance_mask(i)), best_mask_iou(split, truth.instance_mask(i)));
    EXPECT_GE(best_mask_iou(split, truth.instance_mask(i)), 0.8) << s.objects[i].class_name;
  }
}

// The real frames with exact masks: printed boxes (the cracker box, the milk carton), labels (mustard, pepper):
// every object still found whole.
TEST(ColourSplit, RealObjectsWithPrintedLabelsStayWhole) {
  SWOOP_SKIP_WITHOUT_DATA();
  const auto segmenter = make_segmenter(SegmenterConfig{});
  for (const RealFrameFiles& files : real_masked_frames(test::data_dir())) {
    if (files.color.empty()) continue;
    const RealFrame f = load_real_frame(files);
    const double iou = best_mask_iou(segmenter->segment(f.color_bgr, f.depth, files.intrinsics), f.mask);
    std::printf("  %-12s best IoU %.3f\n", files.name.c_str(), iou);
    EXPECT_GE(iou, 0.9) << files.name;
  }
}

TEST(ColourSplit, IsASettingWithUnits) {
  const ColourSplitConfig c = colour_split_fields().from_json(
      nlohmann::json::parse(R"({"enabled": false, "min_seam_step_m": 0.01, "seam_px": 3})"), "t");
  EXPECT_FALSE(c.enabled);
  EXPECT_DOUBLE_EQ(c.min_seam_step_m, 0.01);
  EXPECT_EQ(c.seam_px, 3);
  EXPECT_EQ(
      test::error_code_of([] { colour_split_fields().from_json(nlohmann::json::parse(R"({"seam_px": 0})"), "t"); }),
      ErrorCode::invalid_config);
}

}  // namespace
}  // namespace swoop
