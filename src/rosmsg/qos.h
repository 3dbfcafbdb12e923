#pragma once
// ROS 2's QoS profiles as swoop's topics use them, in one place for the two that say them: the DDS endpoints
// (ros2/dds_node.h) and the recordings of the ROS 2 profile, whose channels tell `ros2 bag play` what to offer.

#include <cstddef>
#include <string>

namespace swoop::ros2 {

struct Qos {
  bool reliable = true;
  std::size_t depth = 10;        // keep last
  bool transient_local = false;  // a late subscriber still gets the last `depth` messages; else volatile
};
inline constexpr Qos kSensorDataQos{false, 5,
                                    false};         // rmw_qos_profile_sensor_data: best effort, volatile, keep last 5
inline constexpr Qos kDefaultQos{true, 10, false};  // rmw_qos_profile_default: reliable, volatile, keep last 10
// tf2_ros's StaticBroadcasterQoS (/tf_static): reliable, transient local, keep last 1, so a node that starts
// later still learns the mounting.
inline constexpr Qos kStaticTransformQos{true, 1, true};

// The profile as rosbag2 writes an MCAP channel's "offered_qos_profiles" (a YAML list of one): numeric policies
// (rmw's enums) and infinite durations, which every rosbag2 from Humble on reads for a file without rosbag2's
// own metadata record.
std::string rosbag2_offered_qos_profiles(const Qos& qos);

}  // namespace swoop::ros2
