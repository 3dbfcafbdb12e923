#include "segmentation/geometric_segmenter.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "io/real_data.h"
#include "segmentation/target_rules.h"
#include "sim/synthetic_scene.h"
#include "support/sim_views.h"
#include "support/test_data.h"

namespace swoop {
namespace {

using test::seen_from;
using test::StandView;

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
    EXPECT_GE(best_mask_iou(instances, frame.mask), 0.8);
    if (files.set == "rgbd_6dof_graspnet") {  // one object in front, clutter far behind
      const auto target = select_target(instances, "", TargetPolicy::highest_score);
      ASSERT_TRUE(target);
      EXPECT_GE(mask_iou(instances[*target].mask, frame.mask), 0.8);
    }
    ++checked;
  }
  EXPECT_EQ(checked, 6);
}

// A bottle on a 40 cm stand, seen by the original's camera on a drone hovering ahead: face-on, at an angle
// (two faces of the stand in view) and far (its top a thin strip).
class BottleOnAStand : public ::testing::TestWithParam<StandView> {};

TEST_P(BottleOnAStand, IsSeparatedFromTheStand) {
  Scene scene;
  scene.objects.push_back(make_bottle({0, 0}, 0.4));
  scene.objects.push_back(make_stand({0, 0}, 0.4, 0.35));
  RenderedFrame frame;
  T_world_camera camera;
  const SensedFrame sensed = seen_from(scene, GetParam(), frame, camera);
  const auto instances = GeometricSegmenter(d455_color_640x480()).segment(sensed.depth);
  EXPECT_GT(best_mask_iou(instances, frame.instance_mask(0)), 0.75);
}

INSTANTIATE_TEST_SUITE_P(Views, BottleOnAStand,
                         ::testing::Values(StandView{1.0, 0.0}, StandView{0.6, 0.75}, StandView{1.2, 1.5},
                                           StandView{1.8, 0.75}));

TEST(GeometricSegmenter, FindsTheStandTopAsARaisedSurfaceFromAfar) {
  Scene scene;
  scene.objects.push_back(make_stand({0, 0}, 0.3, 0.35));
  RenderedFrame frame;
  T_world_camera camera;
  const SensedFrame sensed = seen_from(scene, {1.8, 1.5}, frame, camera);
  const CameraIntrinsics k = d455_color_640x480();
  cv::Mat depth_m;
  sensed.depth.convertTo(depth_m, CV_32F, k.depth_scale_m_per_unit);
  const std::vector<Plane> planes = GeometricSegmenter(k).find_planes(depth_m);
  ASSERT_EQ(planes.size(), 2u);
  ASSERT_TRUE(planes[1].raised);
  // 0.30 m above the floor, centred on the stand, reaching towards its corners (0.25 m from the centre).
  EXPECT_NEAR(planes[0].offset_m - planes[1].offset_m, 0.30, 0.01);
  EXPECT_LT((camera * Position<CameraFrame>{planes[1].centre_m}).metres.head<2>().norm(), 0.08);
  EXPECT_GT(planes[1].radius_m, 0.15);
  EXPECT_LT(planes[1].radius_m, 0.30);
}

// Hand-computed: a raised surface 1 m below the camera (normal -y, towards it), centred at (0, 1, 2),
// reaching 0.2 m.
TEST(Plane, ARaisedSurfaceSupportsOnlyWhatIsOnItAndWithinReach) {
  Plane surface;
  surface.normal = Eigen::Vector3d(0, -1, 0);
  surface.offset_m = 1.0;
  surface.raised = true;
  surface.centre_m = Eigen::Vector3d(0, 1, 2);
  surface.radius_m = 0.2;
  EXPECT_TRUE(surface.supports({0.1, 1.005, 2.1}, 0.01));  // on it, 0.14 m from the centre
  EXPECT_FALSE(surface.supports({0.3, 1.0, 2.0}, 0.01));   // at its height, 0.3 m out
  EXPECT_FALSE(surface.supports({0.0, 1.5, 2.0}, 0.01));   // behind it: the floor's side, not support
  EXPECT_FALSE(surface.supports({0.0, 0.9, 2.0}, 0.01));   // 10 cm above it: an object on it
  Plane floor = surface;
  floor.raised = false;
  EXPECT_TRUE(floor.supports({0.0, 1.5, 2.0}, 0.01));  // a floor supports the whole half-space behind it
}

// A box and a cup beside the bottle, seen from far to either side and from 1.8 m; told the bottle's size, the segmenter
// scores the bottle highest for every noise draw (its extents, read between percentiles, ignore the flying pixels).
TEST(GeometricSegmenter, SizePriorPicksTheBottleAmongDistractors) {
  Scene scene;
  scene.objects.push_back(make_bottle({0, 0}, 0.0));
  scene.objects.push_back(make_box({0.25, 0.35}, 0.0, {0.12, 0.08, 0.18}, 0.4));
  scene.objects.push_back(make_cup({0.2, -0.3}, 0.0));
  GeometricSegmenterConfig config;
  config.expected_length_m = 0.22;
  config.expected_width_m = 0.07;
  for (const StandView view : {StandView{1.56, 1.5}, StandView{1.56, -1.5}, StandView{1.56, -0.5}, StandView{1.8, -1.0},
                               StandView{1.8, -0.5}}) {
    RenderedFrame frame;
    T_world_camera camera;
    seen_from(scene, view, frame, camera);
    for (std::uint32_t seed = 1; seed <= 8; ++seed) {
      const CameraIntrinsics k = d455_color_640x480();
      const SensedFrame sensed = sense(frame.color_bgr, frame.depth_m, k, DepthSensorModel{}, seed);
      const auto instances = GeometricSegmenter(k, config).segment(sensed.depth);
      const auto target = select_target(instances, "", TargetPolicy::highest_score);
      ASSERT_TRUE(target);
      EXPECT_GT(mask_iou(instances[*target].mask, frame.instance_mask(0)), 0.7)
          << "lateral " << view.lateral_m << " seed " << seed;
    }
  }
}

}  // namespace
}  // namespace swoop
