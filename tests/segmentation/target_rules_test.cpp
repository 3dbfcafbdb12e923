// Which instances may be the target: the rules on hand-made instances, what the depth says of real-looking ones
// (simulated D455 frames), and a detector that reports a table as an "oven" (YOLOX-Nano does, on top-down frames)
// next to the object on it.

#include "segmentation/target_rules.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "segmentation/object_measures.h"
#include "segmentation/segmenter.h"
#include "sim/renderer.h"
#include "sim/scene.h"
#include "sim/sensor_model.h"
#include "support/sim_views.h"
#include "support/test_data.h"
#include "support/tiny_yolox.h"

namespace swoop {
namespace {

Instance object(const std::string& name, const cv::Rect& mask_box, float score = 0.8f) {
  Instance i;
  i.class_name = name;
  i.score = score;
  i.mask = cv::Mat::zeros(480, 640, CV_8UC1);
  i.mask(mask_box).setTo(255);
  i.box_px = mask_box;
  i.measures = {true, 0.2, 0.0};
  return i;
}

Instance detected(const std::string& name, const cv::Rect& mask_box, const cv::Rect& detection_box) {
  Instance i = object(name, mask_box);
  i.detection_box_px = detection_box;
  return i;
}

TEST(TargetRules, NeverTargetClassesOnlyWhenAskedForByName) {
  const Instance table = object("dining table", {100, 100, 200, 100});
  EXPECT_NE(target_refusal(table, "", {}).find("no target unless asked for by name"), std::string::npos);
  EXPECT_EQ(target_refusal(table, "dining table", {}), "");
  TargetRules none;
  none.never_targets.clear();
  EXPECT_EQ(target_refusal(table, "", none), "");
  for (const char* c : {"person", "chair", "oven", "toilet", "sink", "car", "dog", "tv"}) {
    EXPECT_NE(std::find(default_never_targets().begin(), default_never_targets().end(), c),
              default_never_targets().end())
        << c;
  }
  for (const char* c : {"bottle", "cup", "bowl", "banana", "teddy bear", "book", "small_object", "object"}) {
    EXPECT_EQ(target_refusal(object(c, {10, 10, 20, 20}), "", {}), "") << c;
  }
}

TEST(TargetRules, SupportAndSizeAreMeasuredNotNamed) {
  Instance top = object("bottle", {100, 100, 50, 50});
  top.measures = {true, 0.2, 0.62};
  EXPECT_EQ(target_refusal(top, "bottle", {}),
            "62 % of its depth lies on a support plane (at most 50 %): it is the surface, not an object on it");
  Instance large = object("object", {100, 100, 50, 50});
  large.measures = {true, 1.234, 0.0};
  EXPECT_EQ(target_refusal(large, "", {}), "1.23 m across, larger than an object (at most 0.60 m)");
  Instance unknown = object("bottle", {100, 100, 50, 50});
  unknown.measures = {};  // nothing measured: the mask's own problem, if any, decides
  EXPECT_EQ(target_refusal(unknown, "bottle", {}), "");
  unknown.mask_problem = "no object in the depth of its box";
  EXPECT_EQ(target_refusal(unknown, "bottle", {}), "no object in the depth of its box");
}

// A box 100 x 100 at (200, 100): a mask of its object spans most of it; one of a thing standing inside a larger
// box spans little of it; one that takes in a neighbour lies partly beyond it (a tenth beyond is allowed).
TEST(TargetRules, ADetectionsMaskMustAgreeWithItsBox) {
  const cv::Rect box(200, 100, 100, 100);
  EXPECT_EQ(target_refusal(detected("bottle", {205, 105, 90, 92}, box), "bottle", {}), "");
  EXPECT_EQ(target_refusal(detected("bottle", {192, 92, 116, 116}, box), "bottle", {}), "");  // within a tenth
  EXPECT_EQ(target_refusal(detected("bottle", {240, 150, 30, 40}, box), "bottle", {}),
            "its mask spans 12 % of its detection box (at least 50 %): the box holds something else, or is the "
            "support");
  EXPECT_EQ(target_refusal(detected("banana", {200, 100, 100, 200}, box), "banana", {}),
            "45 % of its mask lies beyond its detection box (at most 30 %): the mask holds a neighbour");
  // A box of an earlier frame, 60 px off since: judged by size only.
  Instance moved = detected("bottle", {260, 100, 100, 100}, box);
  moved.detection_on_this_frame = false;
  EXPECT_EQ(target_refusal(moved, "bottle", {}), "");
  Instance grown = detected("bottle", {260, 100, 100, 220}, box);
  grown.detection_on_this_frame = false;
  EXPECT_NE(target_refusal(grown, "bottle", {}).find("beyond its detection box"), std::string::npos);
}

TEST(TargetRules, SelectionSkipsRefusedInstancesAndTheNoteSaysWhy) {
  std::vector<Instance> found = {object("oven", {0, 0, 300, 200}, 0.5f), object("bottle", {300, 300, 20, 60}, 0.4f),
                                 detected("bottle", {50, 50, 10, 10}, {0, 0, 200, 200})};
  EXPECT_EQ(select_target(found, "", TargetPolicy::highest_score), 1u);
  EXPECT_EQ(select_target(found, "bottle", TargetPolicy::highest_score), 1u);
  EXPECT_FALSE(select_target({found[0], found[2]}, "", TargetPolicy::highest_score));
  const std::string note = refusal_note(found, "");
  EXPECT_NE(note.find("; oven 0: a oven is no target"), std::string::npos) << note;
  EXPECT_NE(note.find("; bottle 2: its mask spans 0 %"), std::string::npos) << note;
  EXPECT_EQ(note.find("bottle 1"), std::string::npos) << note;
  EXPECT_EQ(refusal_note(found, "cup"), "");
}

TEST(TargetRules, AreSettingsWithUnits) {
  const TargetRules r = target_rules_fields().from_json(
      nlohmann::json::parse(R"({"max_extent_m": 0.4, "never_targets": ["person"], "min_box_cover": 0.6})"), "t");
  EXPECT_DOUBLE_EQ(r.max_extent_m, 0.4);
  EXPECT_DOUBLE_EQ(r.min_box_cover, 0.6);
  EXPECT_EQ(r.never_targets, std::vector<std::string>{"person"});
  for (const char* bad : {R"({"never_targets": "person"})", R"({"never_targets": [3]})", R"({"max_extent_m": -1})",
                          R"({"max_box_beyond": 1.5})"}) {
    EXPECT_EQ(test::error_code_of([&] { target_rules_fields().from_json(nlohmann::json::parse(bad), "t"); }),
              ErrorCode::invalid_config)
        << bad;
  }
}

// A table (80 x 60 cm top, 40 cm high) with a bottle on it, on the floor, seen straight down from 1.2 m: the
// support is the table top.
Scene table_with_bottle() {
  Scene s;
  s.objects.push_back(make_bottle({0.05, 0.0}, 0.4));
  s.objects.push_back(make_object("table", {90, 120, 160},
                                  {std::make_shared<Box>(Eigen::Vector3d(0, 0, 0.2), Eigen::Vector3d(0.8, 0.6, 0.4))},
                                  60000));
  return s;
}

struct TopDown {
  RenderedFrame truth;
  SensedFrame sensed;
};

TopDown top_down_table() {
  TopDown t;
  t.truth = render(table_with_bottle(), d455_color_640x480(), test::top_down(1.2));
  t.sensed = sense(t.truth.color_bgr, t.truth.depth_m, d455_color_640x480(), DepthSensorModel{}, 3);
  return t;
}

TEST(ObjectMeasures, TheTableTopIsSupportAndTheBottleIsBottleSized) {
  const CameraIntrinsics k = d455_color_640x480();
  const TopDown t = top_down_table();
  const GeometricSegmenter geometry(k);
  const FrameGeometry frame = geometry.analyse(t.sensed.depth);
  const ObjectMeasures table = measure_object(t.truth.instance_mask(1), frame, geometry.rays());
  ASSERT_TRUE(table.measured);
  EXPECT_GT(table.support_share, 0.9);
  const ObjectMeasures bottle = measure_object(t.truth.instance_mask(0), frame, geometry.rays());
  ASSERT_TRUE(bottle.measured);
  EXPECT_LT(bottle.support_share, 0.1);
  EXPECT_GT(bottle.extent_m, 0.04);  // seen from above: its top, 7 cm across
  EXPECT_LT(bottle.extent_m, 0.12);
  EXPECT_FALSE(measure_object(cv::Mat::zeros(480, 640, CV_8UC1), frame, geometry.rays()).measured);
}

TEST(ObjectMeasures, ABottleSeenFromTheSideIsAsTallAsItIs) {
  Scene s;
  s.objects.push_back(make_bottle({0, 0}, 0.0));
  RenderedFrame truth;
  T_world_camera camera;
  const SensedFrame sensed = test::seen_from(s, {1.0, 0.0}, truth, camera);
  const GeometricSegmenter geometry(d455_color_640x480());
  const ObjectMeasures m = measure_object(truth.instance_mask(0), geometry.analyse(sensed.depth), geometry.rays());
  EXPECT_NEAR(m.extent_m, 0.22, 0.03);  // body 15 + shoulder 4 + neck 3 cm
  EXPECT_LT(m.support_share, 0.1);      // its lowest 12 mm are within the floor plane's threshold
}

// The detector calls the table top an "oven" (COCO 69) with a box over most of the frame, and sees the bottle:
// without a class named the target is the bottle, never the oven; asked for an oven by name, the answer is a
// refusal that says its mask (the bottle standing inside its box) spans little of its box.
TEST(TargetRules, ATableReportedAsAnOvenIsNeverTheTarget) {
  const TopDown t = top_down_table();
  const cv::Rect table_box = cv::boundingRect(t.truth.instance_mask(1));
  const cv::Rect bottle_box = cv::boundingRect(t.truth.instance_mask(0));
  SegmenterConfig c;
  c.kind = SegmenterKind::yolox;
  c.yolox.model_path = (test::temp_dir("rules_oven") / "tiny_yolox.onnx").string();
  c.yolox.input_size_px = 64;
  test::write_tiny_yolox(
      c.yolox.model_path, 64,
      {test::tiny_yolox_row_for(table_box, 32, 69, 0.6f), test::tiny_yolox_row_for(bottle_box, 8, 39, 0.5f)});
  const auto instances = make_segmenter(c)->segment(t.sensed.color_bgr, t.sensed.depth, d455_color_640x480());
  const auto oven =
      std::find_if(instances.begin(), instances.end(), [](const Instance& i) { return i.class_name == "oven"; });
  ASSERT_NE(oven, instances.end());
  const auto any = select_target(instances, "", TargetPolicy::highest_score);
  ASSERT_TRUE(any) << refusal_note(instances, "");
  EXPECT_GE(mask_iou(instances[*any].mask, t.truth.instance_mask(0)), 0.5) << instances[*any].class_name;
  EXPECT_FALSE(select_target(instances, "oven", TargetPolicy::highest_score));
  const std::string why = target_refusal(*oven, "oven", {});
  std::printf("  the oven asked for by name: %s\n", why.c_str());
  EXPECT_TRUE(why.find("spans") != std::string::npos || why.find("support") != std::string::npos ||
              why.find("no object") != std::string::npos)
      << why;
  const auto bottle = select_target(instances, "bottle", TargetPolicy::highest_score);
  ASSERT_TRUE(bottle) << refusal_note(instances, "bottle");
  EXPECT_GE(mask_iou(instances[*bottle].mask, t.truth.instance_mask(0)), 0.7);
}

}  // namespace
}  // namespace swoop
