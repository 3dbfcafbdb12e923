#include "vision/perception.h"

#include "core/error.h"
#include "core/stopwatch.h"
#include "segmentation/target_rules.h"

namespace swoop {

namespace {

// What a detecting segmenter zooms on next: the target, or else the best detection of the class asked for that
// was refused (out of the depth range, far away: the object the drone is closing in on).
std::optional<cv::Rect> tracked_box(const FramePerception& p, const std::string& class_name) {
  if (p.target) return p.instances[*p.target].box_px;
  if (class_name.empty()) return std::nullopt;
  for (const Instance& i : p.instances) {  // highest score first
    if (i.class_name == class_name && i.detection_box_px) return *i.detection_box_px;
  }
  return std::nullopt;
}

}  // namespace

Perception::Perception(const PerceptionConfig& config)
    : config_(config), segmenter_(make_segmenter(config.segmenter)) {}

const GraspPlanner& Perception::planner_for(const CameraIntrinsics& intrinsics) {
  if (!planner_ || !(planner_->intrinsics() == intrinsics)) planner_.emplace(config_.planner, intrinsics);
  return *planner_;
}

FramePerception Perception::run(const cv::Mat& color, const cv::Mat& depth, const CameraIntrinsics& intrinsics,
                                const DronePose& pose) {
  FramePerception result;
  const Stopwatch segment_time;
  try {
    result.instances = segmenter_->segment(color, depth, intrinsics);
  } catch (const Error& e) {  // a failed forward pass, a depth image of another camera
    result.reason = std::string("segmenter failed (") + kErrorCodeNames.name(e.code()) + "): " + e.what();
  } catch (const std::exception& e) {
    result.reason = std::string("segmenter failed: ") + e.what();
  }
  result.segment_ms = segment_time.elapsed_ms();
  if (!result.usable()) {
    segmenter_->track(std::nullopt);
    return result;
  }
  result.detection = segmenter_->detection_use();
  const TargetSelection& t = config_.target;
  result.target = select_target(result.instances, t.class_name, t.policy, t.rules);
  segmenter_->track(tracked_box(result, t.class_name));
  if (!result.target) {
    result.reason = "no " + (config_.target.class_name.empty() ? "object" : config_.target.class_name) + " among " +
                    std::to_string(result.instances.size()) + " instance(s)" +
                    refusal_note(result.instances, t.class_name, t.rules) +
                    (result.detection.note.empty() ? "" : "; " + result.detection.note);
    return result;
  }
  const Stopwatch plan_time;
  try {
    const Instance& target = result.instances[*result.target];
    result.plan = planner_for(intrinsics).plan(depth, target.mask, color, pose, target.support_up_camera);
    if (!result.plan.usable()) result.reason = kPlanStatusNames.name(result.plan.status) + ": " + result.plan.reason;
  } catch (const Error& e) {
    result.reason = std::string(kErrorCodeNames.name(e.code())) + ": " + e.what();
  }
  result.plan_ms = plan_time.elapsed_ms();
  return result;
}

}  // namespace swoop
