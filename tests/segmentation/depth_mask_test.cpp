#include "segmentation/depth_mask.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "segmentation/target_rules.h"
#include "support/sim_views.h"

namespace swoop {
namespace {

using test::seen_from;
using test::StandView;

// A detector's box around the true mask: grown (positive) or shrunk (negative) by `slack` of its size per side.
Detection detection_around(const cv::Mat& truth, double slack, const std::string& name = "bottle") {
  const cv::Rect t = cv::boundingRect(truth);
  const int dx = cvRound(t.width * slack), dy = cvRound(t.height * slack);
  return {name, 39, 0.8f, cv::Rect(t.x - dx, t.y - dy, t.width + 2 * dx, t.height + 2 * dy) & cv::Rect(0, 0, 640, 480)};
}

struct Seen {
  RenderedFrame frame;
  SensedFrame sensed;
};

Seen look(const Scene& scene, const StandView& view) {
  Seen s;
  T_world_camera camera;
  s.sensed = seen_from(scene, view, s.frame, camera);
  return s;
}

Instance masked(const Seen& s, const Detection& d) {
  const GeometricSegmenter geometry(d455_color_640x480());
  return mask_from_depth(d, geometry.analyse(s.sensed.depth), geometry);
}

TEST(DepthMask, ABoxAroundTheBottleBecomesItsMaskLooseOrTight) {
  Scene scene;
  scene.objects.push_back(make_bottle({0, 0}, 0.0));
  const Seen s = look(scene, {1.0, 0.3});
  const cv::Mat truth = s.frame.instance_mask(0);
  for (double slack : {-0.05, 0.0, 0.1, 0.25}) {
    const Instance bottle = masked(s, detection_around(truth, slack));
    EXPECT_TRUE(bottle.plannable()) << bottle.mask_problem;
    EXPECT_GT(mask_iou(bottle.mask, truth), slack < 0 ? 0.8 : 0.88) << "slack " << slack;
    EXPECT_EQ(bottle.class_name, "bottle");
    EXPECT_NEAR(bottle.median_depth_m, 1.05, 0.1);
  }
}

TEST(DepthMask, TheCupKeepsItsHandleAndTheObjectBehindIsLeftOut) {
  Scene scene;
  scene.objects.push_back(make_cup({0, 0}, 0.0));
  scene.objects.push_back(make_box({0.15, 0.05}, 0.0, {0.08, 0.3, 0.3}, 0.0));  // just behind the cup, in its box
  const Seen s = look(scene, {0.8, -0.25});
  const cv::Mat cup_truth = s.frame.instance_mask(0);
  const Detection box = detection_around(cup_truth, 0.15, "cup");
  ASSERT_GT(cv::countNonZero(s.frame.instance_mask(1)(box.box_px)), 200) << "the box must show behind the cup";
  const Instance cup = masked(s, box);
  EXPECT_GT(mask_iou(cup.mask, cup_truth), 0.88);
  EXPECT_LT(cv::countNonZero(cup.mask & s.frame.instance_mask(1)), 0.01 * cv::countNonZero(cup.mask));  // edge pixels
}

TEST(DepthMask, TheStandUnderTheBottleIsSupportNotObject) {
  Scene scene;
  scene.objects.push_back(make_bottle({0, 0}, 0.4));
  scene.objects.push_back(make_stand({0, 0}, 0.4, 0.35));
  for (const StandView view : {StandView{1.0, 0.0}, StandView{0.6, 0.75}, StandView{1.8, 0.75}}) {
    const Seen s = look(scene, view);
    const cv::Mat truth = s.frame.instance_mask(0);
    const Instance bottle = masked(s, detection_around(truth, 0.1));
    EXPECT_GT(mask_iou(bottle.mask, truth), 0.85) << "view " << view.distance_m << ", " << view.lateral_m;
  }
}

TEST(DepthMask, ABoxWithoutDepthOrMostlySupportIsSaidAndNeverChosen) {
  Scene scene;
  scene.objects.push_back(make_bottle({0, 0}, 0.0));
  const Seen s = look(scene, {1.0, 0.0});
  const GeometricSegmenter geometry(d455_color_640x480());
  cv::Mat blind = s.sensed.depth.clone();
  const Detection bottle = detection_around(s.frame.instance_mask(0), 0.1);
  blind(bottle.box_px).setTo(0);
  const Instance no_depth = mask_from_depth(bottle, geometry.analyse(blind), geometry);
  EXPECT_FALSE(no_depth.plannable());
  EXPECT_NE(no_depth.mask_problem.find("no object in the depth of its box"), std::string::npos);
  EXPECT_EQ(cv::countNonZero(no_depth.mask), 0);

  // A "dining table" over the whole floor: what its depth holds is the bottle standing on it.
  const Instance table =
      mask_from_depth({"dining table", 60, 0.9f, cv::Rect(0, 0, 640, 480)}, geometry.analyse(s.sensed.depth), geometry);
  EXPECT_FALSE(table.plannable());
  EXPECT_NE(table.mask_problem.find("mostly support"), std::string::npos);
  EXPECT_FALSE(select_target({no_depth, table}, "", TargetPolicy::highest_score));
}

TEST(DepthMask, ATouchingNeighbourOutsideTheBoxIsCutAtTheBox) {
  Scene scene;
  scene.objects.push_back(make_bottle({0, 0}, 0.0));
  scene.objects.push_back(make_box({0.0, 0.115}, 0.0, {0.12, 0.16, 0.12}, 0.0));  // touching the bottle's side
  const Seen s = look(scene, {1.0, 0.0});
  const cv::Mat truth = s.frame.instance_mask(0);
  const Instance bottle = masked(s, detection_around(truth, 0.0));
  EXPECT_GT(mask_iou(bottle.mask, truth), 0.75);
  EXPECT_LT(cv::countNonZero(bottle.mask & s.frame.instance_mask(1)), 0.1 * cv::countNonZero(s.frame.instance_mask(1)));
}

}  // namespace
}  // namespace swoop
