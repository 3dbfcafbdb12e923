#include "vision/frame_planner.h"

#include <algorithm>

#include "vision/frame_intake.h"

namespace swoop {

namespace {

// The latency log compares stamps from both machines: wall clock.
FrameTimeline timeline_of(const ReceivedFrame& f) {
  return {f.frame.sequence, f.frame.times.capture_ns, f.frame.times.send_ns, f.received.wall_ns, f.decoded_ns};
}

}  // namespace

FramePlanner::FramePlanner(Perception& perception, SharedPoses& poses, const ServingConfig& serving,
                           LatestSlot<ReceivedFrame>& frames, LatestSlot<PlannedFrame>& plans,
                           const std::vector<std::unique_ptr<PlanObserver>>& observers, ServerLog& log)
    : perception_(perception),
      poses_(poses),
      serving_(serving),
      freshness_(freshness_of(serving)),
      frames_(frames),
      plans_(plans),
      observers_(observers),
      log_(log) {}

void FramePlanner::step(Milliseconds poll) {
  std::optional<ReceivedFrame> frame = frames_.take(poll);
  if (!frame) return;
  if (freshness_.too_old(reference_steady_ns(*frame, serving_), steady_ns())) {
    log_.count([](VisionCounters& c) { ++c.frames_stale; });
    PlannedFrame stale;
    stale.timeline = timeline_of(*frame);
    stale.timeline.stop_at_pickup(now_ns());
    stale.reason = "frame too old when the planner took it";
    offer(*frame, stale, std::nullopt, true);
    return;
  }
  auto [planned, perceived] = plan(*frame);
  offer(*frame, planned, std::move(perceived), false);
  const bool replaced = plans_.put(std::move(planned));
  log_.count([&](VisionCounters& c) {
    ++c.frames_planned;
    c.plans_overwritten += replaced;
  });
}

std::pair<PlannedFrame, std::optional<FramePerception>> FramePlanner::plan(const ReceivedFrame& f) {
  PlannedFrame p;
  p.reference_steady_ns = reference_steady_ns(f, serving_);
  p.reference_wall_ns = reference_wall_ns(f, serving_);
  p.timeline = timeline_of(f);
  const auto pose = poses_.at(p.reference_steady_ns);  // to interpolate, may wait for the bridge's next pose
  p.timeline.picked_ns = now_ns();
  if (!pose) {
    p.reason = "no drone pose within " + milliseconds(serving_.max_pose_gap_s) + " ms of the frame's capture";
    p.timeline.stop_at_pickup(p.timeline.picked_ns);
    return {p, std::nullopt};
  }
  p.pose = *pose;
  // The pose matters beyond the last transform: the round-section fit takes the vertical from it.
  FramePerception result = perception_.run(f.frame.color_bgr, f.frame.depth, f.frame.intrinsics, *pose);
  p.timeline.segmented_ns = p.timeline.picked_ns + static_cast<std::int64_t>(result.segment_ms * 1e6);
  p.timeline.detect_ms = result.detection.detect_ms;
  p.timeline.detection_age_ms = result.detection.age_ms;
  p.timeline.planned_ns = now_ns();
  if (!result.usable()) {
    p.reason = result.reason;
    return {p, std::move(result)};
  }
  p.target_world = result.plan.target_world;
  p.yaw_deg = result.plan.grasp_yaw_deg;
  p.label = result.target_instance()->class_name;
  p.confidence = result.target_instance()->score;
  return {p, std::move(result)};
}

// Nothing is built while no observer would take it; the frame's payloads move into the one outcome they share.
void FramePlanner::offer(ReceivedFrame& f, const PlannedFrame& planned, std::optional<FramePerception> perceived,
                         bool stale) {
  const bool wanted =
      std::any_of(observers_.begin(), observers_.end(), [](const auto& o) { return o->wants_outcomes(); });
  if (!wanted) return;
  PlanOutcome outcome;
  outcome.frame = f.frame;
  outcome.payloads = std::make_shared<const FrameMessage>(std::move(f.payloads));
  outcome.received_ns = f.received.wall_ns;
  outcome.planned = planned;
  outcome.stale = stale;
  outcome.perception = std::move(perceived);
  outcome.counters = log_.counters();
  for (const auto& o : observers_) {
    if (o->wants_outcomes()) o->offer(outcome);
  }
}

}  // namespace swoop
