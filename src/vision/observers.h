#pragma once
// Every observer of the vision server, built from its configuration in one
// place: the run recorder (--record), the live view (--view), the ROS 2 topics
// (--ros2).

#include <memory>
#include <string>
#include <vector>

#include "recording/frame_mcap.h"
#include "vision/plan_observer.h"
#include "vision/view_messages.h"

namespace swoop {

struct ObserverConfig {
  std::string record_mcap;  // every frame the planner takes and its plan, in MCAP (run_recorder.h); empty: none
  RecordProfile record_profile = RecordProfile::foxglove;  // its channels: Foxglove's schemas, or ROS 2's
  std::string view_endpoint;                               // host:port of the live view (live_view.h); empty: none
  std::vector<std::string> view_origins;  // pages of these origins may connect to it, besides its own (Foxglove's)
  std::string view_token_file;            // its token's file (view_token.h), made when missing; empty: no token
  bool ros2 = false;                      // each plan's outcome as ROS 2 topics (ros2_outputs.h)
  int ros2_domain = 0;                    // their DDS domain (ROS_DOMAIN_ID)
  ViewSettings view;                      // how the drone carries the camera, for what they place in the world
};

// The observers asked for, each announced on the log as it opens. Throws their own errors (a file that cannot be
// created, a port that cannot be bound, a participant Fast DDS refuses).
std::vector<std::unique_ptr<PlanObserver>> open_observers(const ObserverConfig& config, ServerLog& log);
// Whether an observer asked for shows or keeps the frames as received (the recorder, the view).
bool observers_keep_payloads(const ObserverConfig& config);

}  // namespace swoop
