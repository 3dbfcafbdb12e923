#pragma once
// What the vision server does with one frame and one drone pose: segment,
// choose the target instance, and run the perception core on its mask.

#include <memory>
#include <optional>

#include "grasp/grasp_planner.h"
#include "segmentation/segmenter.h"
#include "segmentation/target_rules.h"

namespace swoop {

struct TargetSelection {
  std::string class_name;  // COCO name for maskrcnn; empty: any instance
  TargetPolicy policy = TargetPolicy::highest_score;
  TargetRules rules;  // which instances may be the target at all
};

struct PerceptionConfig {
  SegmenterConfig segmenter;
  TargetSelection target;
  PlannerConfig planner;
};

struct FramePerception {
  std::vector<Instance> instances;
  std::optional<std::size_t> target;  // index into instances
  GraspPlan plan;
  std::string reason;  // why there is no usable plan; empty when there is
  double segment_ms = 0.0;
  double plan_ms = 0.0;
  DetectionUse detection;  // which detection labelled the frame (detecting backends)
  bool usable() const { return reason.empty(); }
  const Instance* target_instance() const { return target ? &instances[*target] : nullptr; }
};

class Perception {
 public:
  explicit Perception(const PerceptionConfig& config);  // throws make_segmenter's errors

  // Frames that cannot be planned on (no instance of the class, empty mask, no valid depth, degenerate
  // cloud, a segmenter that failed on the frame) give a FramePerception with a reason, not an exception.
  // Not thread-safe.
  FramePerception run(const cv::Mat& color_bgr, const cv::Mat& depth, const CameraIntrinsics& intrinsics,
                      const DronePose& pose);

  const PerceptionConfig& config() const { return config_; }
  // What runs the segmenter's network and where (Segmenter::engine_summary).
  std::string engine_summary() const { return segmenter_->engine_summary(); }

 private:
  const GraspPlanner& planner_for(const CameraIntrinsics& intrinsics);

  PerceptionConfig config_;
  std::unique_ptr<Segmenter> segmenter_;
  std::optional<GraspPlanner> planner_;
};

}  // namespace swoop
