#include "vision/ros2_outputs.h"

#include "core/clock.h"
#include "vision/ros2_plan_messages.h"

namespace swoop {

Ros2Outputs::Ros2Outputs(Ros2OutputsConfig config)
    : config_(std::move(config)),
      node_(config_.node),
      target_(node_.publisher(kRos2TargetTopic, ros2::kPoseStampedType, ros2::kDefaultQos)) {
  for (std::size_t c = 0; c < kRos2PlanTopics.size(); ++c) {
    const Ros2PlanTopic& t = kRos2PlanTopics[c];
    plan_[c] = node_.publisher(t.topic, *t.type, t.qos);
  }
  // Once: the writer keeps it for every subscriber that comes later, as tf2_ros's static broadcaster does.
  if (auto mounting = ros2_static_transforms(config_.view, now_ns())) {
    static_tf_ = node_.publisher(kTfStaticTopic, ros2::kTfMessageType, ros2::kStaticTransformQos);
    static_tf_->publish(*mounting);
  }
}

void Ros2Outputs::publish_target(const Reply& r) { target_->publish(ros2_target_message(r)); }

void Ros2Outputs::finish(ServerLog& log) {
  log.say("vision: ROS 2: ", frames_not_published(), " frame(s) that could not be published\n");
}

void Ros2Outputs::publish(const PlanOutcome& f) {
  for (const Ros2PlanMessage& m : ros2_plan_messages(f, config_.view)) plan_[m.channel]->publish(m.cdr);
}

}  // namespace swoop
