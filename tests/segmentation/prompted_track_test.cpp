// Prompted masks in a stream: this frame's clusters named and split by an earlier frame's instances, and the
// slow segmenter on its own thread (here a stand-in that returns the rendered truth, slowly).

#include "segmentation/prompted_track.h"

#include <gtest/gtest.h>

#include <chrono>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "segmentation/earlier_instances.h"
#include "sim/renderer.h"
#include "sim/scene.h"
#include "support/sim_views.h"
#include "support/test_data.h"

namespace swoop {
namespace {

Instance of_mask(const std::string& name, const cv::Mat& mask, float score) {
  Instance i;
  i.class_name = name;
  i.score = score;
  i.mask = mask.clone();
  i.box_px = cv::boundingRect(mask);
  i.detection_box_px = i.box_px;
  return i;
}

// A bottle touching the side of a box: depth joins them (one cluster, IoU 0.47 with either).
struct Touching {
  Scene scene;
  RenderedFrame truth;
  SensedFrame sensed;
  Touching() {
    scene.objects.push_back(make_bottle({0, 0}, 0.0));
    scene.objects.push_back(make_box({0.0, 0.085}, 0.0, {0.1, 0.1, 0.06}, 0.0));
    T_world_camera camera;
    sensed = test::seen_from(scene, {1.0, 0.25}, truth, camera);
  }
};

// The earlier masks, shifted 4 px as if the drone had moved since: the joined cluster still comes apart along them,
// each part named by its earlier instance.
TEST(EarlierInstances, AJoinedClusterIsSplitAlongTheEarlierMasksAndNamed) {
  const Touching t;
  const GeometricSegmenter geometry(d455_color_640x480());
  const FrameGeometry frame = geometry.analyse(t.sensed.depth);
  const std::vector<Instance> clusters = geometry.segment(frame);
  const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, 4, 0, 1, 0);
  std::vector<Instance> earlier;
  for (std::size_t i = 0; i < 2; ++i) {
    cv::Mat moved;
    cv::warpAffine(t.truth.instance_mask(i), moved, shift, cv::Size(640, 480));
    earlier.push_back(of_mask(i == 0 ? "bottle" : "book", moved, i == 0 ? 0.9f : 0.6f));
  }
  const auto named = label_from_earlier(clusters, earlier, frame, geometry);
  for (std::size_t i = 0; i < 2; ++i) {
    const std::string name = i == 0 ? "bottle" : "book";
    const auto it = std::find_if(named.begin(), named.end(), [&](const Instance& n) { return n.class_name == name; });
    ASSERT_NE(it, named.end()) << name;
    EXPECT_GE(mask_iou(it->mask, t.truth.instance_mask(i)), 0.8) << name;
    EXPECT_FALSE(it->detection_on_this_frame);
    EXPECT_TRUE(it->measures.measured);
  }
  EXPECT_EQ(label_from_earlier(clusters, {}, frame, geometry).size(), clusters.size());  // nothing earlier: as is
}

// A stand-in for the prompted segmenter: the truth masks, after `delay`.
class SlowTruth : public Segmenter {
 public:
  SlowTruth(std::vector<Instance> truth, std::chrono::milliseconds delay) : truth_(std::move(truth)), delay_(delay) {}
  std::vector<Instance> segment(const cv::Mat&, const cv::Mat&, const CameraIntrinsics&) override {
    std::this_thread::sleep_for(delay_);
    return truth_;
  }
  std::string engine_summary() const override { return "truth"; }

 private:
  std::vector<Instance> truth_;
  std::chrono::milliseconds delay_;
};

TEST(PromptedTrack, FirstFramesAreClustersThenTheNewestPromptedInstancesNameThem) {
  const Touching t;
  std::vector<Instance> truth = {of_mask("bottle", t.truth.instance_mask(0), 0.9f),
                                 of_mask("book", t.truth.instance_mask(1), 0.6f)};
  SegmenterConfig config;
  config.colour_split.enabled = false;  // depth alone joins the two
  PromptedTrack track(std::make_unique<SlowTruth>(truth, std::chrono::milliseconds(150)), config, 5.0);
  const CameraIntrinsics k = d455_color_640x480();
  const auto first = track.segment(t.sensed.color_bgr, t.sensed.depth, k);
  EXPECT_EQ(track.detection_use().note, "no prompted masks yet");
  EXPECT_LT(best_mask_iou(first, t.truth.instance_mask(0)), 0.6);
  std::vector<Instance> later;
  for (int i = 0; i < 100 && track.detection_use().detect_ms < 0.0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    later = track.segment(t.sensed.color_bgr, t.sensed.depth, k);
  }
  ASSERT_GE(track.detection_use().detect_ms, 150.0) << track.detection_use().note;
  EXPECT_GE(track.detection_use().age_ms, 0.0);
  EXPECT_GE(best_mask_iou(later, t.truth.instance_mask(0)), 0.8);
  EXPECT_GE(best_mask_iou(later, t.truth.instance_mask(1)), 0.8);
  EXPECT_EQ(track.engine_summary(), "truth (on its own thread)");
}

TEST(PromptedTrack, OlderPromptedInstancesNameNothingAndSaySo) {
  const Touching t;
  SegmenterConfig config;
  PromptedTrack track(std::make_unique<SlowTruth>(std::vector<Instance>{}, std::chrono::milliseconds(0)), config,
                      0.001);
  const CameraIntrinsics k = d455_color_640x480();
  track.segment(t.sensed.color_bgr, t.sensed.depth, k);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  track.segment(t.sensed.color_bgr, t.sensed.depth, k);
  EXPECT_NE(track.detection_use().note.find("older than 1 ms"), std::string::npos) << track.detection_use().note;
  EXPECT_EQ(test::error_code_of([&] { track.segment(cv::Mat(), t.sensed.depth, k); }), ErrorCode::invalid_argument);
}

}  // namespace
}  // namespace swoop
