#pragma once
// The vision server's third thread: every pose the bridge sends answered at
// once, with the newest plan (no planning on the bridge's clock): a target, the
// last one repeated, or "Nothing" with the reason (reply_policy.h). A pose
// outside the workspace is answered "Nothing" and never used. Reasons a peer
// could repeat at its own rate are said once, then counted.

#include <functional>
#include <memory>
#include <vector>

#include "core/latest_slot.h"
#include "transport/bridge_link.h"
#include "vision/latency.h"
#include "vision/plan_observer.h"
#include "vision/reply_log.h"
#include "vision/reply_policy.h"
#include "vision/shared_poses.h"
#include "vision/vision_config.h"

namespace swoop {

class BridgeResponder {
 public:
  using Send = std::function<void(const std::string& detection)>;  // one encoded Vision.Detection to the bridge
  BridgeResponder(const ServingConfig& serving, SharedPoses& poses, LatestSlot<PlannedFrame>& plans,
                  LatencyLog& latency, ReplyLog& replies, const std::vector<std::unique_ptr<PlanObserver>>& observers,
                  ServerLog& log, bool print_every_reply, Send send);
  // Answers the pose.
  void serve(const PoseRequest& request);
  // Answers the pose "closing": the server stops.
  void close(const PoseRequest& request);

 private:
  void send(Reply reply);  // stamped as it leaves
  void say_nothing(const Reply& reply);
  void print(const Reply& reply);

  ServingConfig serving_;
  ReplyPolicy policy_;
  SharedPoses& poses_;
  LatestSlot<PlannedFrame>& plans_;
  LatencyLog& latency_;
  ReplyLog& replies_;
  const std::vector<std::unique_ptr<PlanObserver>>& observers_;
  ServerLog& log_;
  bool print_every_reply_;
  Send send_;
  RepeatedLines repeated_;
};

}  // namespace swoop
