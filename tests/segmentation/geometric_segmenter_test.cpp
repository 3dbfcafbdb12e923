#include "segmentation/geometric_segmenter.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "io/real_data.h"
#include "sim/synthetic_scene.h"
#include "support/test_data.h"

namespace swoop {
namespace {

double best_iou(const std::vector<Instance>& instances, const cv::Mat& truth) {
  double best = 0.0;
  for (const Instance& i : instances) best = std::max(best, mask_iou(i.mask, truth));
  return best;
}

TEST(GeometricSegmenter, FindsTheSyntheticBottleOnTheFloor) {
  const SyntheticFrame f = render_bottle_scene();
  const GeometricSegmenter segmenter(f.intrinsics);
  const auto instances = segmenter.segment(f.depth);
  ASSERT_EQ(instances.size(), 1u);
  EXPECT_GT(mask_iou(instances[0].mask, f.mask), 0.9);
  EXPECT_EQ(instances[0].class_name, "object");  // 22 cm tall
  EXPECT_NEAR(instances[0].median_depth_m, 1.36, 0.1);
  EXPECT_EQ(instances[0].box_px, cv::boundingRect(instances[0].mask));
}

TEST(GeometricSegmenter, FloorPlaneIsTheWorldsUp) {
  const SyntheticFrame f = render_bottle_scene();
  cv::Mat metres;
  f.depth.convertTo(metres, CV_32F, f.intrinsics.depth_scale_m_per_unit);
  const auto planes = GeometricSegmenter(f.intrinsics).find_planes(metres);
  ASSERT_GE(planes.size(), 1u);
  const T_world_camera T_world_cam = world_from_camera(f.pose, CameraMounting{}, PoseConvention{});
  EXPECT_GT(T_world_cam.rotate(planes[0].normal).z(), 0.999);  // towards the camera: up
  // A plane's offset is the camera's distance to it: here its height above the floor.
  EXPECT_NEAR(planes[0].offset_m, T_world_cam.translation_m().z(), 0.01);
}

TEST(GeometricSegmenter, SizePriorRaisesTheScoreOfMatchingObjects) {
  const SyntheticFrame f = render_bottle_scene();
  GeometricSegmenterConfig bottle, box;
  bottle.expected_length_m = 0.22;
  bottle.expected_width_m = 0.07;
  box.expected_length_m = 0.5;
  box.expected_width_m = 0.4;
  const float bottle_score = GeometricSegmenter(f.intrinsics, bottle).segment(f.depth).at(0).score;
  const float box_score = GeometricSegmenter(f.intrinsics, box).segment(f.depth).at(0).score;
  EXPECT_GT(bottle_score, 2 * box_score);
}

TEST(GeometricSegmenter, NanAndOutOfRangeDepthIsIgnored) {
  const SyntheticFrame f = render_bottle_scene();
  cv::Mat metres;
  f.depth.convertTo(metres, CV_32F, f.intrinsics.depth_scale_m_per_unit);
  metres(cv::Rect(0, 0, 640, 40)).setTo(std::nanf(""));
  metres(cv::Rect(0, 40, 640, 10)).setTo(99.0f);
  const auto instances = GeometricSegmenter(f.intrinsics).segment(metres);
  ASSERT_EQ(instances.size(), 1u);
  EXPECT_GT(mask_iou(instances[0].mask, f.mask), 0.9);
  EXPECT_TRUE(GeometricSegmenter(f.intrinsics).segment(cv::Mat::zeros(480, 640, CV_16UC1)).empty());
}

TEST(GeometricSegmenter, BadImagesAreNamedErrors) {
  const GeometricSegmenter segmenter(d455_color_640x480());
  EXPECT_EQ(test::error_code_of([&] { segmenter.segment(cv::Mat::zeros(240, 320, CV_16UC1)); }),
            ErrorCode::size_mismatch);
  EXPECT_EQ(test::error_code_of([&] { segmenter.segment(cv::Mat::zeros(480, 640, CV_8UC3)); }),
            ErrorCode::invalid_argument);
}

// The frames with an exact object mask: the milk carton and the five 6-DoF GraspNet objects.
TEST(GeometricSegmenter, RealFramesWithExactMasks) {
  SWOOP_SKIP_WITHOUT_DATA();
  int checked = 0;
  for (const RealFrameFiles& files : real_masked_frames(test::data_dir())) {
    const bool exact = files.set == "rgbd_6dof_graspnet" || files.name == "kinect_milk";
    if (!exact) continue;
    SCOPED_TRACE(files.name);
    const RealFrame frame = load_real_frame(files);
    const auto instances = GeometricSegmenter(files.intrinsics).segment(frame.depth);
    EXPECT_GE(best_iou(instances, frame.mask), 0.8);
    if (files.set == "rgbd_6dof_graspnet") {  // one object in front, clutter far behind
      const auto target = select_target(instances, "", TargetPolicy::highest_score);
      ASSERT_TRUE(target);
      EXPECT_GE(mask_iou(instances[*target].mask, frame.mask), 0.8);
    }
    ++checked;
  }
  EXPECT_EQ(checked, 6);
}

}  // namespace
}  // namespace swoop

#include "sim/renderer.h"
#include "sim/scene.h"
#include "sim/sensor_model.h"

namespace swoop {
namespace {

// A bottle on a 40 cm stand, seen by the original's camera on a drone hovering 1 m away.
TEST(GeometricSegmenter, SeparatesAnObjectFromTheStandItStandsOn) {
  Scene scene;
  scene.objects.push_back(make_bottle({0, 0}, 0.4));
  scene.objects.push_back(make_stand({0, 0}, 0.4, 0.35));
  const CameraIntrinsics k = d455_color_640x480();
  DronePose pose;
  pose.position_m = {-1.0, 0.0, 0.85};
  const T_world_camera camera = world_from_camera(pose, CameraMounting{}, PoseConvention{});
  const RenderedFrame frame = render(scene, k, camera);
  const SensedFrame sensed = sense(frame.color_bgr, frame.depth_m, k, DepthSensorModel{}, 1);
  const auto instances = GeometricSegmenter(k).segment(sensed.depth);
  double best = 0.0;
  for (const Instance& i : instances) best = std::max(best, mask_iou(i.mask, frame.instance_mask(0)));
  EXPECT_GT(best, 0.75);
}

}  // namespace
}  // namespace swoop
