#pragma once
// ROS 2 topics over Fast DDS without ROS: a participant whose publishers and
// subscriptions use ROS 2's names (rt/ topics, pkg::msg::dds_::T_ types) and
// QoS profiles, carrying CDR messages (ros_messages.h) as they are, so a ROS 2
// node (rmw_fastrtps or any rmw on DDS) matches them unchanged.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rosmsg/qos.h"
#include "rosmsg/ros_messages.h"

namespace swoop::ros2 {

// The receive buffer a participant asks for unless the user's Fast DDS profile sets one: a raw 640 x 480 image's
// fragments arrive as one burst.
inline constexpr std::uint32_t kReceiveBufferBytes = 4u << 20;

// How far a participant looks for others, as ROS 2 says it: ROS_AUTOMATIC_DISCOVERY_RANGE (Iron and later; its
// SYSTEM_DEFAULT is subnet here: the user's Fast DDS profile decides), and ROS_LOCALHOST_ONLY=1 (Humble), which wins.
enum class DiscoveryRange { subnet, localhost, off };
struct Discovery {
  DiscoveryRange range = DiscoveryRange::subnet;
  std::string said;  // which variable chose it, or why a value was not understood; empty for the default
};
// As rcl reads the two variables (each may be null): an unknown range is localhost, as rcl falls back.
Discovery discovery_from(const char* localhost_only, const char* automatic_discovery_range);
Discovery discovery_from_environment();
// "discovery on this machine only (ROS_LOCALHOST_ONLY=1)", for a process's start line.
std::string describe(const Discovery& discovery);

struct DdsNodeConfig {
  int domain_id = 0;           // ROS_DOMAIN_ID
  std::string name = "swoop";  // the participant's name, as DDS tools show it
  // A received message over this is dropped: never reassembled (a reader's pools are this size), counted when
  // Fast DDS says so (a whole one; one in fragments goes unsaid). 16 MiB holds a raw 1920 x 1200 rgb8 image.
  std::size_t max_message_bytes = 16u << 20;
  Discovery discovery = discovery_from_environment();
};

class DdsPublisher {
 public:
  virtual ~DdsPublisher() = default;
  virtual void publish(const CdrBytes& message) = 0;
  virtual std::size_t matched() const = 0;  // subscriptions matched now
};

struct DdsNodeCounters {
  std::uint64_t received = 0;
  std::uint64_t refused = 0;  // over max_message_bytes: this node's, and the process's that Fast DDS's pools refused
};

class DdsNode {
 public:
  using OnMessage = std::function<void(CdrBytes)>;  // on Fast DDS's thread: keep it short

  // Throws swoop::Error(socket_error) when Fast DDS cannot create the participant.
  explicit DdsNode(DdsNodeConfig config);
  ~DdsNode();
  DdsNode(const DdsNode&) = delete;
  DdsNode& operator=(const DdsNode&) = delete;

  // Throws swoop::Error(invalid_argument) for a topic that is not /ns/name, socket_error when Fast DDS refuses.
  std::unique_ptr<DdsPublisher> publisher(const std::string& ros_topic, const RosType& type, Qos qos);
  // Deletes the participant with its readers and writers: no callback runs after it returns. Idempotent; the
  // destructor calls it, and an owner whose callbacks use its other members calls it first.
  void close();
  void subscribe(const std::string& ros_topic, const RosType& type, Qos qos, OnMessage on_message);
  DdsNodeCounters counters() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swoop::ros2
