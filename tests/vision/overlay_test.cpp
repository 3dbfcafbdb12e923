// The overlay's marks, hand-computed: a point on the optical axis lands on the principal point, and Foxglove's
// pixels start at the first pixel's corner, half a pixel from OpenCV's.

#include "vision/overlay.h"

#include <gtest/gtest.h>

namespace swoop {
namespace {

CameraIntrinsics pinhole() {
  CameraIntrinsics k;
  k.width_px = 100;
  k.height_px = 80;
  k.fx_px = 100.0;
  k.fy_px = 100.0;
  k.cx_px = 50.0;
  k.cy_px = 40.0;
  return k;
}

TEST(OverlayMarks, TheTargetContactsAndOutlineLandWhereTheCameraSeesThem) {
  GraspPlan plan;
  plan.status = PlanStatus::ok;
  plan.target_camera = Position<CameraFrame>{{0.0, 0.0, 1.0}};  // on the optical axis
  ContactPair contacts;
  contacts.first_m = {-0.1, 0.0, 1.0};  // 10 px left of the principal point
  contacts.second_m = {0.2, 0.1, 2.0};  // 10 px right, 5 px down
  plan.contacts = contacts;
  cv::Mat mask = cv::Mat::zeros(80, 100, CV_8UC1);
  mask(cv::Rect(20, 10, 5, 4)).setTo(255);  // columns 20..24, rows 10..13

  const ImageMarks marks = overlay_marks(mask, plan, pinhole());
  ASSERT_EQ(marks.circles.size(), 3u);
  EXPECT_DOUBLE_EQ(marks.circles[0].centre.x_px, 50.5);
  EXPECT_DOUBLE_EQ(marks.circles[0].centre.y_px, 40.5);
  EXPECT_DOUBLE_EQ(marks.circles[1].centre.x_px, 40.5);
  EXPECT_DOUBLE_EQ(marks.circles[2].centre.x_px, 60.5);
  EXPECT_DOUBLE_EQ(marks.circles[2].centre.y_px, 45.5);
  ASSERT_EQ(marks.lines.size(), 2u);  // the outline, the contacts' line
  const ImagePolyline& outline = marks.lines[0];
  EXPECT_TRUE(outline.closed);
  ASSERT_EQ(outline.points.size(), 4u);  // the rectangle's corners
  EXPECT_DOUBLE_EQ(outline.points[0].x_px, 20.5);
  EXPECT_DOUBLE_EQ(outline.points[0].y_px, 10.5);
  EXPECT_FALSE(marks.lines[1].closed);
  ASSERT_EQ(marks.texts.size(), 1u);
  EXPECT_EQ(marks.texts[0].text.substr(0, 2), "ok");
}

TEST(OverlayMarks, APointBehindTheCameraIsNotMarked) {
  GraspPlan plan;
  plan.target_camera = Position<CameraFrame>{{0.0, 0.0, -1.0}};
  EXPECT_TRUE(overlay_marks(cv::Mat(), plan, pinhole()).circles.empty());
}

}  // namespace
}  // namespace swoop
