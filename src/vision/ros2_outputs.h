#pragma once
// `swoop vision --ros2`: each planned frame's outcome as ROS 2 topics, over
// Fast DDS without ROS (ros2/), for a robot whose flight stack listens there:
//   /swoop/target        geometry_msgs/PoseStamped in "world": the target each reply sent the bridge (smoothed),
//                        the grasp yaw as orientation, stamped with its frame's capture
//   /swoop/estimate      the same type: each planned frame's own estimate, before smoothing
//   /swoop/detections    vision_msgs/Detection3DArray: the target's class, score and box in "world";
//                        empty for a frame without a target
//   /swoop/object_cloud  sensor_msgs/PointCloud2 in "world": the object cloud (sensor-data QoS)
//   /tf                  tf2_msgs/TFMessage: world -> body, only for frames a pose was found for
//   /tf_static           tf2_msgs/TFMessage: body -> camera when the mounting is a rotation, sent once at the start
//                        and kept for late subscribers (reliable, transient local, keep last 1, as tf2_ros)
// Stamped with the frame's capture; reliable, keep last 10, except the cloud and /tf_static. Its own thread publishes
// the newest planned frame only: a slow network never holds up the planner.

#include <array>
#include <memory>
#include <optional>

#include "core/latest_worker.h"
#include "ros2/dds_node.h"
#include "vision/perception.h"
#include "vision/plan_observer.h"
#include "vision/reply.h"
#include "vision/view_messages.h"

namespace swoop {

struct Ros2OutputsConfig {
  ros2::DdsNodeConfig node;
  ViewSettings view;
};

class Ros2Outputs : public PlanObserver {
 public:
  // Throws swoop::Error(socket_error) when Fast DDS refuses the participant or a topic.
  explicit Ros2Outputs(Ros2OutputsConfig config);
  ~Ros2Outputs() override {  // their work uses the publishers
    worker_.stop();
    replies_.stop();
  }
  Ros2Outputs(const Ros2Outputs&) = delete;
  Ros2Outputs& operator=(const Ros2Outputs&) = delete;
  // Frames planned on: a stale one has nothing to publish.
  void offer(const PlanOutcome& outcome) override {
    if (!outcome.stale) worker_.offer(outcome);
  }
  // The target the bridge was sent, on /swoop/target: published on a thread of its own (a reliable write may wait).
  void note_reply(const Reply& reply) override {
    if (carries_target(reply)) replies_.offer(reply);
  }
  void finish(ServerLog& log) override;
  bool publishes_mounting() const { return static_tf_ != nullptr; }
  std::uint64_t frames_not_published() const { return worker_.failures() + replies_.failures(); }

 private:
  void publish(const PlanOutcome& f);

  Ros2OutputsConfig config_;
  ros2::DdsNode node_;
  std::unique_ptr<ros2::DdsPublisher> target_;
  std::array<std::unique_ptr<ros2::DdsPublisher>, 4> plan_;  // kRos2PlanTopics' (ros2_plan_messages.h)
  std::unique_ptr<ros2::DdsPublisher> static_tf_;            // none for a mounting no rotation says
  LatestWorker<PlanOutcome> worker_{[this](const PlanOutcome& f) { publish(f); }};  // stopped first (destructor)
  LatestWorker<Reply> replies_{[this](const Reply& r) { publish_target(r); }};      // so is this
  void publish_target(const Reply& r);
};

}  // namespace swoop
