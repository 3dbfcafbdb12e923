#pragma once
// `swoop vision --view HOST:PORT`: what the server sees and plans, live, over
// the Foxglove WebSocket protocol (foxglove/foxglove_server.h), in Foxglove's
// own schemas, for Foxglove, Lichtblick or the built-in page (GET /):
//   /camera/color/compressed   CompressedImage: the JPEG as received (encoded only for imagezmq frames)
//   /camera/depth/image        RawImage 16UC1
//   the overlay, the object cloud, the scene and /tf         (view_messages.h)
//   /swoop/target              PoseInFrame in "world": the target each reply sent the bridge, the grasp yaw as
//                              orientation, stamped with its frame's capture
//   /swoop/estimate            PoseInFrame: each planned frame's own estimate, before smoothing
//   /swoop/status              JSON: the plan (plan_json.h), frame age, counts, the last reply to the bridge
// Every message is stamped with the frame's capture time. Its own thread builds
// them from the newest planned frame only (a slower view skips frames, the
// planner never waits), and only for channels someone subscribes to.

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/latest_worker.h"
#include "foxglove/foxglove_server.h"
#include "vision/perception.h"
#include "vision/plan_observer.h"
#include "vision/reply.h"
#include "vision/view_messages.h"
#include "vision/vision_counters.h"
#include "wire/frame_message.h"

namespace swoop {

struct LiveViewConfig {
  FoxgloveServerConfig server;
  ViewSettings view;
};

class LiveView : public PlanObserver {
 public:
  // Throws FoxgloveServer's errors for an endpoint it cannot listen on.
  explicit LiveView(LiveViewConfig config);
  ~LiveView();
  LiveView(const LiveView&) = delete;
  LiveView& operator=(const LiveView&) = delete;

  // Whether anyone subscribes to anything: when not, the server need not hand frames over.
  bool wants_outcomes() const override;
  void offer(const PlanOutcome& outcome) override;  // the colour as received (native frames), else encoded
  void note_reply(const Reply& reply) override;
  void finish(ServerLog& log) override;  // its counts
  std::uint16_t port() const;
  FoxgloveServerCounters counters() const;
  std::uint64_t frames_not_shown() const { return worker_.failures(); }  // a message that could not be built

 private:
  void show(const PlanOutcome& v);
  nlohmann::json status_json(const PlanOutcome& v) const;

  LiveViewConfig config_;
  FoxgloveServer server_;
  mutable std::mutex reply_mutex_;
  std::optional<Reply> last_reply_;
  LatestWorker<PlanOutcome> worker_{[this](const PlanOutcome& v) { show(v); }};  // stopped first (destructor)
};

}  // namespace swoop
