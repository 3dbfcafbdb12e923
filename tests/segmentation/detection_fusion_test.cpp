#include "segmentation/detection_fusion.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "support/sim_views.h"

namespace swoop {
namespace {

using test::seen_from;

struct Fused {
  RenderedFrame frame;
  std::vector<Instance> clusters, fused;
};

// Boxes around the true masks of the named objects (shifted by `shift_px`, as a detection of an earlier frame
// would be), fused with the geometric clusters of the sensed frame.
Fused fuse_scene(const Scene& scene, const std::vector<std::pair<std::size_t, std::string>>& detected,
                 DetectionSource source, int shift_px = 0) {
  Fused f;
  T_world_camera camera;
  const SensedFrame sensed = seen_from(scene, {1.0, 0.2}, f.frame, camera);
  const GeometricSegmenter geometry(d455_color_640x480());
  const FrameGeometry frame = geometry.analyse(sensed.depth);
  f.clusters = geometry.segment(frame);
  std::vector<Detection> detections;
  for (const auto& [object, name] : detected) {
    detections.push_back({name, 0, 0.8f, cv::boundingRect(f.frame.instance_mask(object)) + cv::Point(shift_px, 0)});
  }
  f.fused = fuse_detections(detections, f.clusters, frame, geometry, source);
  return f;
}

const Instance* named(const std::vector<Instance>& instances, const std::string& name) {
  for (const Instance& i : instances) {
    if (i.class_name == name) return &i;
  }
  return nullptr;
}

// Two bottles side by side, touching, that a segmenter gave as one cluster: two instances after fusion.
TEST(DetectionFusion, AClusterHoldingTwoDetectionsIsSplitBetweenThem) {
  Scene scene;
  scene.objects.push_back(make_bottle({0, -0.036}, 0.0));
  scene.objects.push_back(make_bottle({0, 0.036}, 0.0, BottleShape{0.035, 0.10, 0.03, 0.013, 0.02}));
  RenderedFrame frame;
  T_world_camera camera;
  const SensedFrame sensed = seen_from(scene, {1.0, 0.2}, frame, camera);
  const GeometricSegmenter geometry(d455_color_640x480());
  const FrameGeometry geometry_of_frame = geometry.analyse(sensed.depth);
  Instance both;
  both.class_name = "object";
  both.mask = frame.instance_mask(0) | frame.instance_mask(1);
  both.box_px = cv::boundingRect(both.mask);
  for (const DetectionSource source : {DetectionSource::this_frame, DetectionSource::earlier_frame}) {
    Fused f;
    f.frame = frame;
    const std::vector<Detection> detections = {{"bottle", 39, 0.8f, cv::boundingRect(frame.instance_mask(0))},
                                               {"cup", 41, 0.7f, cv::boundingRect(frame.instance_mask(1))}};
    f.fused = fuse_detections(detections, {both}, geometry_of_frame, geometry, source);
    const Instance* tall = named(f.fused, "bottle");
    const Instance* short_one = named(f.fused, "cup");
    ASSERT_TRUE(tall && short_one);
    EXPECT_GT(mask_iou(tall->mask, f.frame.instance_mask(0)), 0.8);
    EXPECT_GT(mask_iou(short_one->mask, f.frame.instance_mask(1)), 0.8);
    EXPECT_EQ(cv::countNonZero(tall->mask & short_one->mask), 0);
  }
}

// Per-class NMS keeps a "bottle" and a "cup" on one cylinder: one object under two names, both given its mask.
TEST(DetectionFusion, OneObjectUnderTwoClassesIsNotSplit) {
  Scene scene;
  scene.objects.push_back(make_bottle({0, 0}, 0.0));
  const Fused f = fuse_scene(scene, {{0, "bottle"}, {0, "cup"}}, DetectionSource::earlier_frame);
  const Instance* bottle = named(f.fused, "bottle");
  const Instance* cup = named(f.fused, "cup");
  ASSERT_TRUE(bottle && cup);
  EXPECT_GT(mask_iou(bottle->mask, f.frame.instance_mask(0)), 0.85);
  EXPECT_GT(mask_iou(cup->mask, f.frame.instance_mask(0)), 0.85);
}

// Detect-then-track: boxes from a frame before, 12 px off, still label the right clusters, pixel-exact.
TEST(DetectionFusion, BoxesOfAnEarlierFrameLabelThisFramesClusters) {
  Scene scene;
  scene.objects.push_back(make_bottle({0, 0}, 0.0));
  scene.objects.push_back(make_cup({0.1, -0.3}, 0.0));
  const Fused f = fuse_scene(scene, {{0, "bottle"}}, DetectionSource::earlier_frame, 12);
  const Instance* bottle = named(f.fused, "bottle");
  ASSERT_TRUE(bottle);
  EXPECT_GT(mask_iou(bottle->mask, f.frame.instance_mask(0)), 0.85);
  EXPECT_FLOAT_EQ(bottle->score, 0.8f);
  // The cup, undetected, keeps the geometric segmenter's size label, after the detections.
  ASSERT_EQ(f.fused.size(), 2u);
  EXPECT_EQ(f.fused[0].class_name, "bottle");
  EXPECT_EQ(f.fused[1].class_name, "small_object");
  EXPECT_GT(mask_iou(f.fused[1].mask, f.frame.instance_mask(1)), 0.7);
}

TEST(DetectionFusion, ADetectionWithoutAClusterGetsItsOwnDepthMask) {
  Scene scene;
  scene.objects.push_back(make_bottle({0, 0}, 0.0));
  RenderedFrame frame;
  T_world_camera camera;
  const SensedFrame sensed = seen_from(scene, {1.0, 0.2}, frame, camera);
  const GeometricSegmenter geometry(d455_color_640x480());
  const Detection d{"bottle", 39, 0.7f, cv::boundingRect(frame.instance_mask(0))};
  const auto fused = fuse_detections({d}, {}, geometry.analyse(sensed.depth), geometry, DetectionSource::earlier_frame);
  ASSERT_EQ(fused.size(), 1u);
  EXPECT_GT(mask_iou(fused[0].mask, frame.instance_mask(0)), 0.85);
}

}  // namespace
}  // namespace swoop
