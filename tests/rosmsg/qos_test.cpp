// The QoS a ROS 2 recording says its topics were offered with, as rosbag2 writes it (rosbag2_storage's qos.cpp,
// metadata before version 9: rmw's enums as numbers), checked against text written by hand.

#include "rosmsg/qos.h"

#include <gtest/gtest.h>

namespace swoop::ros2 {
namespace {

TEST(OfferedQos, TheStaticTransformProfileIsReliableTransientLocalKeepLastOne) {
  EXPECT_EQ(rosbag2_offered_qos_profiles(kStaticTransformQos),
            "- history: 1\n"
            "  depth: 1\n"
            "  reliability: 1\n"
            "  durability: 1\n"
            "  deadline:\n"
            "    sec: 9223372036\n"
            "    nsec: 854775807\n"
            "  lifespan:\n"
            "    sec: 9223372036\n"
            "    nsec: 854775807\n"
            "  liveliness: 1\n"
            "  liveliness_lease_duration:\n"
            "    sec: 9223372036\n"
            "    nsec: 854775807\n"
            "  avoid_ros_namespace_conventions: false\n");
}

TEST(OfferedQos, SensorDataIsBestEffortVolatileKeepLastFive) {
  const std::string yaml = rosbag2_offered_qos_profiles(kSensorDataQos);
  EXPECT_NE(yaml.find("  depth: 5\n  reliability: 2\n  durability: 2\n"), std::string::npos) << yaml;
}

}  // namespace
}  // namespace swoop::ros2
