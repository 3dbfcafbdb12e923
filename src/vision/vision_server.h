#pragma once
// The offboard vision server: frames in from the camera (any frame protocol, or
// realsense-ros topics), poses in from the bridge (and a pose topic), targets
// out, in three threads joined by one-item slots (the latest wins: nothing
// queues): the frame intake (frame_intake.h) decodes frames; the planner
// (frame_planner.h) segments and plans each one as soon as it arrives, with the
// drone pose at that frame's capture time; the bridge responder
// (bridge_responder.h) answers each pose at once with the newest plan. Every
// plan goes to the observers (observers.h). A frame older than the configured
// age, or with no pose near its capture time, gives "Nothing": never stale data.

#include <atomic>
#include <iosfwd>
#include <memory>
#include <string>

#include "ros2/realsense_receiver.h"
#include "transport/bridge_link.h"
#include "transport/frame_link.h"
#include "vision/latency.h"
#include "vision/observers.h"
#include "vision/perception.h"
#include "vision/vision_config.h"
#include "vision/vision_counters.h"

namespace swoop {

// Where frames and poses come from.
struct VisionInputs {
  FrameLinkConfig frames;                                       // the REP binds (the SUB connects)
  CameraIntrinsics imagezmq_intrinsics = d455_color_640x480();  // imagezmq frames carry none
  // Frames from realsense-ros (ros2/realsense_receiver.h) instead of `frames`' protocol; camera empty: none.
  ros2::RealsenseTopics ros2_camera{"", false};
  std::string bridge_endpoint = kDefaultBridgeEndpoint;  // the REP connects to the bridge's REQ
  // Plain text (the original bridge's) or CURVE; the frame link's is frames.security. A link in plain text on
  // TCP is announced as such in the log at start.
  LinkSecurity bridge_security = PlainText{};
  std::string ros2_pose_topic;  // geometry_msgs/PoseStamped drone poses, beside the bridge's; empty: none
  int ros2_domain = 0;          // the DDS domain of every ROS 2 topic, in and out (ROS_DOMAIN_ID)
};

// What it writes and says besides the replies.
struct VisionOutputs {
  std::string reply_csv;         // one row per reply (frame, pose, raw and sent target, kind, reason)
  std::string latency_csv;       // one row per planned frame
  ObserverConfig observers;      // --record, --view, --ros2 (its domain: the inputs')
  double summary_every_s = 5.0;  // periodic latency summary on the log; 0: only at the end
  bool print_frames = false;     // one log line per reply
};

struct VisionServerConfig {
  VisionInputs inputs;
  PerceptionConfig perception;
  ServingConfig serving;
  VisionOutputs outputs;
  Milliseconds poll{50};            // how often waits look at the stop flag
  Milliseconds closing_wait{2000};  // at stop, how long to wait for the bridge to ask, to answer "closing"
};

class VisionServer {
 public:
  // Binds and connects at once: throws swoop::Error(socket_error) for unusable endpoints, and the
  // segmenter's and the observers' errors.
  VisionServer(const VisionServerConfig& config, std::ostream& log);
  ~VisionServer();
  VisionServer(const VisionServer&) = delete;
  VisionServer& operator=(const VisionServer&) = delete;

  // Serves until `stop` is set, then answers the bridge's next pose with "closing".
  void run(const std::atomic<bool>& stop);

  VisionCounters counters() const;
  const LatencyLog& latency() const;
  std::string frame_endpoint() const;  // resolved when the config binds port "*"
  std::string engine_summary() const;  // the segmenter's network and where it runs; empty without one

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace swoop
