#pragma once
// How the vision server chooses its answer to a bridge request, apart from any
// socket or thread: the newest plan (if one came since the last request) is
// placed when its frame is young enough and its target inside the workspace;
// with no new plan, the last target is repeated while its frame is young;
// otherwise "Nothing", with the reason. Times are on the steady clock
// (core/clock.h), passed in, so a test chooses them.

#include <cstdint>
#include <optional>

#include "vision/reply.h"
#include "vision/target_smoother.h"
#include "vision/workspace.h"

namespace swoop {

// How old a frame may be.
// Built from the serving settings (freshness_of in vision_config.h), which hold the defaults.
struct Freshness {
  double max_age_s;   // a frame older than this (since capture) is never used
  double max_lead_s;  // stamped further ahead of this clock: refused (forged, or a camera clock gone wrong)

  double age_s(std::int64_t reference_steady_ns, std::int64_t now_steady_ns) const;
  bool stamped_ahead(std::int64_t reference_steady_ns, std::int64_t now_steady_ns) const;
  // Too old, or stamped ahead: either way never young.
  bool too_old(std::int64_t reference_steady_ns, std::int64_t now_steady_ns) const;
};

class ReplyPolicy {
 public:
  ReplyPolicy(const Freshness& freshness, const Workspace& workspace, const SmoothingConfig& smoothing);

  // The answer to a request that carried `request_pose`; `new_plan` is the plan taken since the last request, if
  // any. A placed target goes into the smoother and becomes the one repeated.
  Reply answer(const std::optional<PlannedFrame>& new_plan, const DronePose& request_pose, std::int64_t now_steady_ns);

 private:
  Reply place(const PlannedFrame& p, const DronePose& request_pose, std::int64_t now_steady_ns);
  Reply repeat_or_nothing(const DronePose& request_pose, std::int64_t now_steady_ns);

  Freshness freshness_;
  Workspace workspace_;
  TargetSmoother smoother_;
  std::optional<PlannedFrame> last_;  // the last one sent as a target
};

}  // namespace swoop
