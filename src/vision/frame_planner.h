#pragma once
// The vision server's second thread: the newest frame segmented and planned
// with the drone pose at its capture time (interpolated from the bridge's recent
// poses, or extrapolated), offered to every observer and put in the slot the
// bridge's next pose takes the newest plan from. A frame too old when taken, or
// without a pose near its capture, is planned as nothing, with the reason.

#include <memory>
#include <vector>

#include "core/latest_slot.h"
#include "transport/frame_link.h"
#include "vision/perception.h"
#include "vision/plan_observer.h"
#include "vision/shared_poses.h"
#include "vision/vision_config.h"

namespace swoop {

class FramePlanner {
 public:
  FramePlanner(Perception& perception, SharedPoses& poses, const ServingConfig& serving,
               LatestSlot<ReceivedFrame>& frames, LatestSlot<PlannedFrame>& plans,
               const std::vector<std::unique_ptr<PlanObserver>>& observers, ServerLog& log);
  // The newest frame, or nothing within `poll`.
  void step(Milliseconds poll);
  // One frame's plan, and what perception made of it when it ran (not for a frame without a pose).
  std::pair<PlannedFrame, std::optional<FramePerception>> plan(const ReceivedFrame& frame);

 private:
  void offer(ReceivedFrame& frame, const PlannedFrame& planned, std::optional<FramePerception> perceived, bool stale);

  Perception& perception_;
  SharedPoses& poses_;
  ServingConfig serving_;
  Freshness freshness_;
  LatestSlot<ReceivedFrame>& frames_;
  LatestSlot<PlannedFrame>& plans_;
  const std::vector<std::unique_ptr<PlanObserver>>& observers_;
  ServerLog& log_;
};

}  // namespace swoop
