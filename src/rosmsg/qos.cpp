#include "rosmsg/qos.h"

namespace swoop::ros2 {

namespace {

// RMW_DURATION_INFINITE as rosbag2 writes it: no deadline, lifespan or lease.
std::string infinite(const char* name) {
  return std::string("  ") + name + ":\n    sec: 9223372036\n    nsec: 854775807\n";
}

}  // namespace

std::string rosbag2_offered_qos_profiles(const Qos& qos) {
  // rmw's enums: history keep last 1; reliability reliable 1, best effort 2; durability transient local 1,
  // volatile 2; liveliness automatic 1.
  return "- history: 1\n  depth: " + std::to_string(qos.depth) + "\n  reliability: " + (qos.reliable ? "1" : "2") +
         "\n  durability: " + (qos.transient_local ? "1" : "2") + "\n" + infinite("deadline") + infinite("lifespan") +
         "  liveliness: 1\n" + infinite("liveliness_lease_duration") + "  avoid_ros_namespace_conventions: false\n";
}

}  // namespace swoop::ros2
