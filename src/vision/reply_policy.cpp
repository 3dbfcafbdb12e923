#include "vision/reply_policy.h"

namespace swoop {

double Freshness::age_s(std::int64_t reference_steady_ns, std::int64_t now_steady_ns) const {
  return static_cast<double>(now_steady_ns - reference_steady_ns) * 1e-9;
}

bool Freshness::stamped_ahead(std::int64_t reference_steady_ns, std::int64_t now_steady_ns) const {
  return -age_s(reference_steady_ns, now_steady_ns) > max_lead_s;
}

bool Freshness::too_old(std::int64_t reference_steady_ns, std::int64_t now_steady_ns) const {
  return age_s(reference_steady_ns, now_steady_ns) > max_age_s || stamped_ahead(reference_steady_ns, now_steady_ns);
}

ReplyPolicy::ReplyPolicy(const Freshness& freshness, const Workspace& workspace, const SmoothingConfig& smoothing)
    : freshness_(freshness), workspace_(workspace), smoother_(smoothing) {}

Reply ReplyPolicy::answer(const std::optional<PlannedFrame>& new_plan, const DronePose& request_pose,
                          std::int64_t now_steady_ns) {
  return new_plan ? place(*new_plan, request_pose, now_steady_ns) : repeat_or_nothing(request_pose, now_steady_ns);
}

// A new plan, answered unless its frame has grown too old while waiting for the bridge.
Reply ReplyPolicy::place(const PlannedFrame& p, const DronePose& request_pose, std::int64_t now_steady_ns) {
  Reply r = reply_about(p, ReplyKind::nothing);
  if (!p.target_world) {
    r.pose = request_pose;
    r.reason = p.reason;
    return r;
  }
  if (freshness_.too_old(p.reference_steady_ns, now_steady_ns)) {
    r.reason = "stale frame: " + milliseconds(freshness_.age_s(p.reference_steady_ns, now_steady_ns)) + " ms old";
    return r;
  }
  if (auto why = workspace_.refuses(*p.target_world)) {
    r.reason = *why;
    return r;
  }
  r.kind = ReplyKind::target;
  r.raw = *p.target_world;
  smoother_.add({*r.raw, p.reference_steady_ns});
  r.sent = smoother_.current(now_steady_ns);
  last_ = p;
  return r;
}

// No new plan: the smoothed target again while the frame behind it is young enough, else Nothing.
Reply ReplyPolicy::repeat_or_nothing(const DronePose& request_pose, std::int64_t now_steady_ns) {
  Reply nothing;
  nothing.pose = request_pose;
  if (!last_ || freshness_.too_old(last_->reference_steady_ns, now_steady_ns)) {
    nothing.reason = "no frame younger than " + milliseconds(freshness_.max_age_s) + " ms";
    return nothing;
  }
  Reply r = reply_about(*last_, ReplyKind::repeat);
  r.sent = smoother_.current(now_steady_ns);
  if (!r.sent) {
    nothing.reason = "no recent estimate";
    return nothing;
  }
  return r;
}

}  // namespace swoop
