#include "ros2/dds_node.h"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <iostream>
#include <map>
#include <mutex>

#include "core/error.h"

namespace swoop::ros2 {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
namespace transport = eprosima::fastdds::rtps;

namespace {

constexpr std::uint32_t kEncapsulationBytes = 4;

// Samples a reader's fixed pools refused, this process's (Fast DDS says so in its log, naming no reader).
std::atomic<std::uint64_t> g_refused_by_pools{0};

// Fast DDS's log, through swoop: a sample over a reader's pools is counted, not printed (a peer sending many would
// fill the log, one line each); anything else is printed as Fast DDS would, on stderr.
class FastDdsLog : public eprosima::fastdds::dds::LogConsumer {
 public:
  void Consume(const eprosima::fastdds::dds::Log::Entry& entry) override {
    if (entry.message.find("larger than the history payload size") != std::string::npos) {
      ++g_refused_by_pools;
      return;
    }
    std::cerr << "Fast DDS [" << (entry.context.category ? entry.context.category : "") << "]: " << entry.message
              << std::endl;
  }
};

void take_fast_dds_log() {
  static std::once_flag once;
  std::call_once(once, [] {
    eprosima::fastdds::dds::Log::ClearConsumers();
    eprosima::fastdds::dds::Log::RegisterConsumer(std::make_unique<FastDdsLog>());
  });
}

// A message type whose samples are CDR bytes, encapsulation included: Fast DDS carries them as they are, under
// the type's ROS 2 DDS name, so it matches the rosidl-generated type of a ROS 2 peer.
class RawCdrType : public dds::TopicDataType {
 public:
  RawCdrType(const char* dds_name, std::size_t max_bytes, std::uint32_t type_bytes, std::atomic<std::uint64_t>* refused)
      : max_bytes_(max_bytes), refused_(refused) {
    setName(dds_name);
    m_typeSize = type_bytes;
    m_isGetKeyDefined = false;
  }

  bool serialize(void* data, rtps::SerializedPayload_t* payload) override {
    const auto& bytes = *static_cast<const CdrBytes*>(data);
    if (bytes.size() < kEncapsulationBytes) return false;
    payload->reserve(static_cast<std::uint32_t>(bytes.size()));
    std::memcpy(payload->data, bytes.data(), bytes.size());
    payload->length = static_cast<std::uint32_t>(bytes.size());
    payload->encapsulation = static_cast<std::uint16_t>(bytes[1]);
    return true;
  }

  bool deserialize(rtps::SerializedPayload_t* payload, void* data) override {
    if (payload->length > max_bytes_ || payload->length < kEncapsulationBytes) {
      ++*refused_;
      return false;
    }
    static_cast<CdrBytes*>(data)->assign(payload->data, payload->data + payload->length);
    return true;
  }

  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    const auto size = static_cast<std::uint32_t>(static_cast<const CdrBytes*>(data)->size());
    return [size] { return size; };
  }

  void* createData() override { return new CdrBytes(); }
  void deleteData(void* data) override { delete static_cast<CdrBytes*>(data); }
  bool getKey(void*, rtps::InstanceHandle_t*, bool) override { return false; }

 private:
  std::size_t max_bytes_;
  std::atomic<std::uint64_t>* refused_;
};

class Listener : public dds::DataReaderListener {
 public:
  Listener(DdsNode::OnMessage on_message, std::atomic<std::uint64_t>* received)
      : on_message_(std::move(on_message)), received_(received) {}
  void on_data_available(dds::DataReader* reader) override {
    CdrBytes sample;
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      ++*received_;
      on_message_(std::move(sample));
      sample = CdrBytes();
    }
  }

 private:
  DdsNode::OnMessage on_message_;
  std::atomic<std::uint64_t>* received_;
};

template <class EndpointQos>
EndpointQos with_ros_qos(EndpointQos q, Qos qos) {
  q.reliability().kind = qos.reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  q.durability().kind = qos.transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = static_cast<std::int32_t>(qos.depth);
  q.endpoint().history_memory_policy = rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  return q;
}

// A reader's payloads are fixed at the type's size (the node's cap): Fast DDS refuses a sample that declares more
// before it reassembles a byte of it (a whole one is said in its log: counted), so no peer can make it hold more.
// One payload is made at the start, the rest as samples come (calloc'd: untouched pages cost nothing), at most the
// history's depth and one in reassembly.
dds::DataReaderQos read_pools(dds::DataReaderQos q, Qos qos) {
  q.endpoint().history_memory_policy = rtps::PREALLOCATED_MEMORY_MODE;
  const auto most = static_cast<std::int32_t>(qos.depth) + 1;
  q.resource_limits().max_samples = most;
  q.resource_limits().max_samples_per_instance = most;
  q.resource_limits().max_instances = 1;
  q.resource_limits().allocated_samples = 1;
  q.resource_limits().extra_samples = 1;
  return q;
}

class Writer : public DdsPublisher {
 public:
  explicit Writer(dds::DataWriter* writer) : writer_(writer) {}
  void publish(const CdrBytes& message) override { writer_->write(const_cast<CdrBytes*>(&message)); }
  std::size_t matched() const override {
    dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return static_cast<std::size_t>(status.current_count);
  }

 private:
  dds::DataWriter* writer_;  // owned by the participant
};

}  // namespace

struct DdsNode::Impl {
  DdsNodeConfig config;
  dds::DomainParticipant* participant = nullptr;
  dds::Publisher* publisher = nullptr;
  dds::Subscriber* subscriber = nullptr;
  std::map<std::string, dds::Topic*> topics;
  std::vector<std::unique_ptr<Listener>> listeners;  // outlive their readers
  std::atomic<std::uint64_t> received{0}, refused{0};
  std::mutex mutex;

  std::map<std::string, bool> reads_type;  // registered for readers (pools at the cap) or for writers

  // A node reads or writes a type, not both: its pools' size is a reader's cap, or a writer's first guess (a
  // writer's pools grow).
  dds::Topic* topic(const std::string& ros_topic, const RosType& type, bool reading) {
    const std::string name = dds_topic(ros_topic);
    std::lock_guard lock(mutex);
    if (!participant) throw Error(ErrorCode::socket_error, "the ROS 2 node is closed: no topic " + ros_topic);
    if (auto found = topics.find(name); found != topics.end()) {
      if (found->second->get_type_name() != type.dds_name) {
        throw Error(ErrorCode::invalid_argument,
                    "ROS topic " + ros_topic + " is already of type " + found->second->get_type_name());
      }
      return found->second;
    }
    if (const auto known = reads_type.find(type.dds_name); known != reads_type.end() && known->second != reading) {
      throw Error(ErrorCode::invalid_argument, std::string("a ROS 2 node either reads or writes ") + type.ros_name);
    }
    reads_type[type.dds_name] = reading;
    const auto type_bytes = reading ? static_cast<std::uint32_t>(config.max_message_bytes) : 1024u;
    dds::TypeSupport support(new RawCdrType(type.dds_name, config.max_message_bytes, type_bytes, &refused));
    if (participant->find_type(type.dds_name).empty() &&
        support.register_type(participant) != ReturnCode_t::RETCODE_OK) {
      throw Error(ErrorCode::socket_error, std::string("Fast DDS refused the type ") + type.dds_name);
    }
    dds::Topic* t = participant->create_topic(name, type.dds_name, dds::TOPIC_QOS_DEFAULT);
    if (!t) throw Error(ErrorCode::socket_error, "Fast DDS refused the topic " + name);
    topics[name] = t;
    return t;
  }
};

namespace {

// What rmw_fastrtps does for each range. Localhost: UDP on the loopback interface only, so that the participant
// announces 127.0.0.1 (a peer bound to loopback, as rmw_cyclonedds is in that mode, can answer nothing else),
// and shared memory beside it. Off: no participant but this one.
void limit_discovery(dds::DomainParticipantQos& qos, DiscoveryRange range) {
  if (range == DiscoveryRange::localhost) {
    auto udp = std::make_shared<transport::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList.emplace_back("127.0.0.1");
    udp->receiveBufferSize = qos.transport().listen_socket_buffer_size;
    qos.transport().use_builtin_transports = false;
    qos.transport().user_transports.push_back(udp);
    qos.transport().user_transports.push_back(std::make_shared<transport::SharedMemTransportDescriptor>());
  } else if (range == DiscoveryRange::off) {
    qos.allocation().participants.initial = 1;
    qos.allocation().participants.maximum = 1;
    qos.allocation().participants.increment = 0;
    qos.wire_protocol().builtin.metatrafficMulticastLocatorList.clear();
    qos.wire_protocol().builtin.metatrafficUnicastLocatorList.push_back(rtps::Locator_t());
  }
}

// A user's Fast DDS XML profile (FASTRTPS_DEFAULT_PROFILES_FILE, or DEFAULT_FASTRTPS_PROFILES.xml in the working
// directory) is where the participant starts: interfaces, transports, buffers are theirs to choose. On top, unless the
// profile sets one, a receive buffer that holds a raw camera frame's burst of UDP fragments: with the OS default
// (212 KB) best effort loses most 640 x 480 images crossing a network (the kernel caps it at net.core.rmem_max).
dds::DomainParticipantQos participant_qos(const DdsNodeConfig& config) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  factory->load_profiles();
  dds::DomainParticipantQos qos = factory->get_default_participant_qos();
  qos.name(config.name);
  if (qos.transport().listen_socket_buffer_size == 0) qos.transport().listen_socket_buffer_size = kReceiveBufferBytes;
  limit_discovery(qos, config.discovery.range);
  return qos;
}

}  // namespace

Discovery discovery_from(const char* localhost_only, const char* automatic_discovery_range) {
  if (localhost_only && std::string(localhost_only) == "1") {
    return {DiscoveryRange::localhost, "ROS_LOCALHOST_ONLY=1"};
  }
  const std::string range = automatic_discovery_range ? automatic_discovery_range : "";
  if (range.empty()) return {};
  const std::string said = "ROS_AUTOMATIC_DISCOVERY_RANGE=" + range;
  if (range == "SUBNET" || range == "SYSTEM_DEFAULT") return {DiscoveryRange::subnet, said};
  if (range == "LOCALHOST") return {DiscoveryRange::localhost, said};
  if (range == "OFF") return {DiscoveryRange::off, said};
  return {DiscoveryRange::localhost,
          said + " is not OFF, LOCALHOST, SUBNET or SYSTEM_DEFAULT: localhost, as ROS 2 does"};
}

Discovery discovery_from_environment() {
  return discovery_from(std::getenv("ROS_LOCALHOST_ONLY"), std::getenv("ROS_AUTOMATIC_DISCOVERY_RANGE"));
}

std::string describe(const Discovery& discovery) {
  static constexpr const char* kRanges[] = {"discovery on the subnet", "discovery on this machine only",
                                            "discovery off: no other participant"};
  std::string text = kRanges[static_cast<int>(discovery.range)];
  if (!discovery.said.empty()) text += " (" + discovery.said + ")";
  return text;
}

DdsNode::DdsNode(DdsNodeConfig config) : impl_(std::make_unique<Impl>()) {
  take_fast_dds_log();
  impl_->config = std::move(config);
  const dds::DomainParticipantQos qos = participant_qos(impl_->config);
  impl_->participant = dds::DomainParticipantFactory::get_instance()->create_participant(impl_->config.domain_id, qos);
  if (!impl_->participant) {
    throw Error(ErrorCode::socket_error,
                "Fast DDS could not create a participant on domain " + std::to_string(impl_->config.domain_id));
  }
  impl_->publisher = impl_->participant->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  impl_->subscriber = impl_->participant->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (!impl_->publisher || !impl_->subscriber) {
    close();  // the destructor of a constructor that throws never runs
    throw Error(ErrorCode::socket_error, "Fast DDS refused an endpoint");
  }
}

DdsNode::~DdsNode() { close(); }

void DdsNode::close() {
  if (!impl_->participant) return;
  impl_->participant->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(impl_->participant);
  impl_->participant = nullptr;
  impl_->publisher = nullptr;
  impl_->subscriber = nullptr;
}

std::unique_ptr<DdsPublisher> DdsNode::publisher(const std::string& ros_topic, const RosType& type, Qos qos) {
  dds::Topic* topic = impl_->topic(ros_topic, type, false);
  dds::DataWriter* writer = impl_->publisher->create_datawriter(topic, with_ros_qos(dds::DATAWRITER_QOS_DEFAULT, qos));
  if (!writer) throw Error(ErrorCode::socket_error, "Fast DDS refused a writer on " + ros_topic);
  return std::make_unique<Writer>(writer);
}

void DdsNode::subscribe(const std::string& ros_topic, const RosType& type, Qos qos, OnMessage on_message) {
  dds::Topic* topic = impl_->topic(ros_topic, type, true);
  auto listener = std::make_unique<Listener>(std::move(on_message), &impl_->received);
  dds::DataReader* reader = impl_->subscriber->create_datareader(
      topic, read_pools(with_ros_qos(dds::DATAREADER_QOS_DEFAULT, qos), qos), listener.get());
  if (!reader) throw Error(ErrorCode::socket_error, "Fast DDS refused a reader on " + ros_topic);
  std::lock_guard lock(impl_->mutex);
  impl_->listeners.push_back(std::move(listener));
}

DdsNodeCounters DdsNode::counters() const {
  return {impl_->received.load(), impl_->refused.load() + g_refused_by_pools.load()};
}

}  // namespace swoop::ros2
