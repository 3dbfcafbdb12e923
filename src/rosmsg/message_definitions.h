#pragma once
// The ROS 2 message definitions of the types swoop writes, as rosbag2 keeps them in an MCAP file's schemas
// (schema encoding "ros2msg"): the type's .msg fields (ROS 2 Humble; vision_msgs 4.1), then each type it uses,
// once, after a line of 80 '=' and "MSG: pkg/Type". A reader that has none of these packages (Foxglove,
// `ros2 bag` on another machine, the MCAP CLI) decodes the CDR from this text alone.

#include <string>

#include "rosmsg/ros_messages.h"

namespace swoop::ros2 {

// Throws swoop::Error(invalid_argument) for a type this file does not define.
std::string message_definition(const RosType& type);

}  // namespace swoop::ros2
