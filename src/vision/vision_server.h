#pragma once
// The offboard vision server: frames in from the camera (any frame protocol),
// poses in from the bridge, targets out, in three threads joined by one-item
// slots (the latest wins: nothing queues). The receiver decodes frames; the
// planner segments and plans each one as soon as it arrives, with the drone
// pose at that frame's capture time, interpolated from the bridge's recent
// poses (or extrapolated, see pose_history.h); the bridge thread answers each pose at once with the newest plan (no
// planning on the bridge's clock).
// A frame older than the configured age, or with no pose near its capture
// time, gives "Nothing": never stale data.

#include <atomic>
#include <cstdint>
#include <iosfwd>
#include <string>

#include "ros2/realsense_receiver.h"
#include "transport/bridge_link.h"
#include "transport/frame_link.h"
#include "vision/latency.h"
#include "vision/perception.h"
#include "vision/pose_history.h"
#include "vision/vision_config.h"
#include "vision/vision_counters.h"

namespace swoop {

struct VisionServerConfig {
  FrameLinkConfig frames;                                // the REP binds (the SUB connects)
  std::string bridge_endpoint = kDefaultBridgeEndpoint;  // the REP connects to the bridge's REQ
  // Plain text (the original bridge's) or CURVE; the frame link's is frames.security. A link in plain text on
  // TCP is announced as such in the log at start.
  LinkSecurity bridge_security = PlainText{};
  CameraIntrinsics imagezmq_intrinsics = d455_color_640x480();  // imagezmq frames carry none
  PerceptionConfig perception;
  ServingConfig serving;
  Milliseconds poll{50};            // how often waits look at the stop flag
  Milliseconds closing_wait{2000};  // at stop, how long to wait for the bridge to ask, to answer "closing"
  std::string reply_csv;            // one row per reply (frame, pose, raw and sent target, kind, reason)
  std::string latency_csv;          // one row per planned frame
  std::string record_mcap;          // every frame the planner takes and its target, in MCAP (run_recorder.h)
  std::string view_endpoint;        // host:port of the live view (live_view.h); empty: none
  bool ros2 = false;                // each plan's outcome as ROS 2 topics (ros2_outputs.h)
  int ros2_domain = 0;              // the DDS domain of every ROS 2 topic (ROS_DOMAIN_ID)
  // Frames from realsense-ros (ros2/realsense_receiver.h) instead of `frames`' protocol; topics.camera empty: none.
  ros2::RealsenseTopics ros2_camera{"", false};
  std::string ros2_pose_topic;   // geometry_msgs/PoseStamped drone poses, beside the bridge's; empty: none
  double summary_every_s = 5.0;  // periodic latency summary on the log; 0: only at the end
  bool print_frames = false;     // one log line per planned frame
};

class VisionServer {
 public:
  // Binds and connects at once: throws swoop::Error(socket_error) for unusable endpoints, and the
  // segmenter's load errors.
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
