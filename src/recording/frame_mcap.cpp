#include "recording/frame_mcap.h"

#include <zlib.h>
#include <zstd.h>

#include <cmath>
#include <cstring>

#include "NativeFrame.pb.h"
#include "core/error.h"
#include "foxglove/foxglove_messages.h"
#include "geometry/euler.h"
#include "recording/mcap_writer.h"
#include "rosmsg/message_definitions.h"

namespace swoop {

namespace {

constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
constexpr std::uint64_t kMostRecordBytes = 64ull << 20;  // writers chunk at 1-4 MiB
constexpr std::uint8_t kChannelOpcode = 0x04, kMessageOpcode = 0x05, kChunkOpcode = 0x06, kDataEndOpcode = 0x0F;

std::string as_string(const std::vector<std::uint8_t>& v) { return {v.begin(), v.end()}; }

// Bounds-checked reading of MCAP's little-endian fields.
class Cursor {
 public:
  Cursor(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint64_t uint(int bytes) {
    need(static_cast<std::size_t>(bytes));
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= std::uint64_t{data_[pos_ + static_cast<std::size_t>(i)]} << (8 * i);
    pos_ += static_cast<std::size_t>(bytes);
    return v;
  }
  std::string string() {
    const std::uint64_t n = uint(4);
    return {reinterpret_cast<const char*>(take(n)), static_cast<std::size_t>(n)};
  }
  const std::uint8_t* take(std::uint64_t n) {
    need(n);
    const std::uint8_t* p = data_ + pos_;
    pos_ += static_cast<std::size_t>(n);
    return p;
  }
  std::size_t remaining() const { return size_ - pos_; }

 private:
  void need(std::uint64_t n) const {
    if (n > size_ - pos_) throw Error(ErrorCode::corrupt_payload, "MCAP record ends inside a field");
  }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

std::vector<std::uint8_t> chunk_records(Cursor& chunk) {
  chunk.uint(8);  // message start time
  chunk.uint(8);  // message end time
  const std::uint64_t size = chunk.uint(8);
  const auto crc = static_cast<std::uint32_t>(chunk.uint(4));
  const std::string compression = chunk.string();
  const std::uint64_t stored = chunk.uint(8);
  const std::uint8_t* bytes = chunk.take(stored);
  if (size > kMostRecordBytes) throw Error(ErrorCode::oversized_payload, "MCAP chunk beyond 64 MiB");
  std::vector<std::uint8_t> records(static_cast<std::size_t>(size));
  if (compression == "zstd") {
    const std::size_t n = ZSTD_decompress(records.data(), records.size(), bytes, static_cast<std::size_t>(stored));
    if (ZSTD_isError(n) || n != size) throw Error(ErrorCode::corrupt_payload, "MCAP chunk does not decompress");
  } else if (compression.empty() && stored == size) {
    std::memcpy(records.data(), bytes, records.size());
  } else {
    throw Error(ErrorCode::unsupported_format, "MCAP chunk compressed with '" + compression + "'");
  }
  if (crc != 0 && crc != static_cast<std::uint32_t>(crc32(0L, records.data(), static_cast<uInt>(records.size())))) {
    throw Error(ErrorCode::corrupt_payload, "MCAP chunk fails its CRC");
  }
  return records;
}

}  // namespace

std::uint16_t add_protobuf_channel(McapWriter& mcap, const MessageSchema& schema, const std::string& topic) {
  return mcap.add_channel({mcap.add_schema(schema.name, "protobuf", schema.descriptor_set), topic, "protobuf", {}});
}

RecordProfile record_profile_named(const std::string& name) {
  if (name == "foxglove") return RecordProfile::foxglove;
  if (name == "ros2") return RecordProfile::ros2;
  throw Error(ErrorCode::invalid_argument, "record profile '" + name + "': foxglove or ros2");
}

std::uint16_t add_ros2_channel(McapWriter& mcap, const ros2::RosType& type, const std::string& topic,
                               const ros2::Qos& qos) {
  const std::string definition = ros2::message_definition(type);
  const std::uint16_t schema = mcap.add_schema(
      type.ros_name, "ros2msg", {reinterpret_cast<const std::uint8_t*>(definition.data()), definition.size()});
  return mcap.add_channel({schema, topic, "cdr", {{"offered_qos_profiles", ros2::rosbag2_offered_qos_profiles(qos)}}});
}

FrameMcapWriter::FrameMcapWriter(const std::string& path, RecordProfile profile)
    : profile_(profile), mcap_(std::make_unique<McapWriter>(path, profile == RecordProfile::ros2 ? "ros2" : "")) {
  if (profile_ == RecordProfile::ros2) {
    // As realsense-ros offers its camera's topics.
    color_ = add_ros2_channel(*mcap_, ros2::kCompressedImageType, kRos2ColorTopic, ros2::kSensorDataQos);
    depth_ = add_ros2_channel(*mcap_, ros2::kImageType, kRos2DepthTopic, ros2::kSensorDataQos);
    calibration_ = add_ros2_channel(*mcap_, ros2::kCameraInfoType, kCalibrationTopic, ros2::kSensorDataQos);
  } else {
    color_ = add_protobuf_channel(*mcap_, schema_of(FoxgloveType::compressed_image), kColorTopic);
    depth_ = add_protobuf_channel(*mcap_, schema_of(FoxgloveType::raw_image), kDepthTopic);
    native_ = add_protobuf_channel(*mcap_, schema_of(recording::NativeFrame::descriptor()), kNativeTopic);
    calibration_ = add_protobuf_channel(*mcap_, schema_of(FoxgloveType::camera_calibration), kCalibrationTopic);
  }
  target_ = add_pose_channel(kTargetTopic);
}

std::uint16_t FrameMcapWriter::add_pose_channel(const std::string& topic) {
  if (profile_ == RecordProfile::ros2)
    return add_ros2_channel(*mcap_, ros2::kPoseStampedType, topic, ros2::kDefaultQos);
  return add_protobuf_channel(*mcap_, schema_of(FoxgloveType::pose_in_frame), topic);
}

namespace {

ros2::Image depth_image_of(const cv::Mat& depth, const ros2::Header& header) {
  ros2::Image i;
  i.header = header;
  i.height = static_cast<std::uint32_t>(depth.rows);
  i.width = static_cast<std::uint32_t>(depth.cols);
  i.encoding = "16UC1";
  i.step = static_cast<std::uint32_t>(depth.cols * 2);
  const cv::Mat packed = depth.isContinuous() ? depth : depth.clone();
  i.data.assign(packed.data, packed.data + packed.total() * 2);
  return i;
}

}  // namespace

// The same frame in ROS 2's messages, as realsense-ros and image_transport publish them.
void FrameMcapWriter::write_ros2(const FrameMessage& payloads, const DecodedFrame& frame, std::uint64_t log_ns) {
  const auto sequence = static_cast<std::uint32_t>(frame.sequence);
  const auto capture_ns = static_cast<std::uint64_t>(frame.times.capture_ns);
  const ros2::Header header(frame.times.capture_ns, kCameraFrameId);
  if (!payloads.header.empty()) {  // imagezmq frames keep no JPEG
    mcap_->write(color_, sequence, log_ns, capture_ns,
                 ros2::encode(ros2::CompressedImage{header, "bgr8; jpeg compressed bgr8", payloads.color}));
  }
  mcap_->write(depth_, sequence, log_ns, capture_ns, ros2::encode(depth_image_of(frame.depth, header)));
  mcap_->write(calibration_, sequence, log_ns, capture_ns,
               ros2::encode(ros2::camera_info_of(frame.intrinsics, header)));
  ++frames_;
}

FrameMcapWriter::~FrameMcapWriter() = default;

void FrameMcapWriter::write(const FrameMessage& payloads, const DecodedFrame& frame, std::int64_t received_ns) {
  const auto sequence = static_cast<std::uint32_t>(frame.sequence);
  const auto log_ns = static_cast<std::uint64_t>(received_ns);
  const auto capture_ns = static_cast<std::uint64_t>(frame.times.capture_ns);
  if (profile_ == RecordProfile::ros2) return write_ros2(payloads, frame, log_ns);

  const bool native_bytes = !payloads.header.empty();  // imagezmq frames keep none: depth and targets only
  if (native_bytes) {
    mcap_->write(color_, sequence, log_ns, capture_ns,
                 compressed_image_message(frame.times.capture_ns, kCameraFrameId, payloads.color, "jpeg"));
  }

  mcap_->write(depth_, sequence, log_ns, capture_ns,
               depth_image_message(frame.times.capture_ns, kCameraFrameId, frame.depth));
  mcap_->write(calibration_, sequence, log_ns, capture_ns,
               camera_calibration_message(frame.times.capture_ns, kCameraFrameId, frame.intrinsics));

  if (!native_bytes) {
    ++frames_;
    return;
  }
  recording::NativeFrame native;
  native.set_header(payloads.header);
  native.set_color(as_string(payloads.color));
  native.set_depth(as_string(payloads.depth));
  mcap_->write(native_, sequence, log_ns, capture_ns, serialised(native));
  ++frames_;
}

void FrameMcapWriter::write_target(std::uint64_t sequence, std::int64_t capture_ns, std::int64_t log_ns,
                                   const Position<WorldFrame>& target, double yaw_rad) {
  write_pose(target_, sequence, capture_ns, log_ns, target, yaw_rad);
}

void FrameMcapWriter::write_pose(std::uint16_t channel, std::uint64_t sequence, std::int64_t capture_ns,
                                 std::int64_t log_ns, const Position<WorldFrame>& target, double yaw_rad) {
  const MessageBytes pose =
      profile_ == RecordProfile::ros2
          ? ros2::encode(ros2::PoseStamped{{capture_ns, kWorldFrameId}, {target.metres, yaw_rotation(yaw_rad)}})
          : pose_message(capture_ns, kWorldFrameId, target.metres, yaw_rotation(yaw_rad));
  mcap_->write(channel, static_cast<std::uint32_t>(sequence), static_cast<std::uint64_t>(log_ns),
               static_cast<std::uint64_t>(capture_ns), pose);
}

void FrameMcapWriter::close() { mcap_->close(); }

FrameMcapReader::FrameMcapReader(const std::string& path) : path_(path), in_(path, std::ios::binary) {
  if (!in_) throw Error(ErrorCode::file_not_found, path + ": no such MCAP file");
  in_.seekg(0, std::ios::end);
  size_ = static_cast<std::uint64_t>(in_.tellg());
  rewind();
}

FrameMcapReader::~FrameMcapReader() = default;

void FrameMcapReader::rewind() {
  in_.clear();
  in_.seekg(0);
  std::uint8_t magic[8] = {};
  in_.read(reinterpret_cast<char*>(magic), sizeof magic);
  if (!in_ || std::memcmp(magic, kMagic, sizeof magic) != 0) {
    throw Error(ErrorCode::unsupported_format, path_ + ": not an MCAP file");
  }
  pending_.clear();
  next_pending_ = 0;
  bytes_lost_ = 0;
}

std::optional<FrameMessage> FrameMcapReader::next() {
  while (next_pending_ == pending_.size()) {
    if (load_next_chunk()) continue;
    if (!native_channel_) {
      throw Error(ErrorCode::unsupported_format, path_ + ": no " + std::string(kNativeTopic) +
                                                     " channel, so no frames to replay (a file of the ROS 2 "
                                                     "profile is for ROS 2 tools: record with the default one)");
    }
    return std::nullopt;
  }
  return std::move(pending_[next_pending_++]);
}

// What one record adds: a channel (the native one's id), a native frame, or a chunk's records. MCAP forbids a
// chunk in a chunk: refused, so that one record decompresses to at most one chunk's 64 MiB (a nested file of 3 KB
// would otherwise expand by 64 MiB a level).
void FrameMcapReader::take_record(std::uint8_t opcode, const std::uint8_t* data, std::size_t size, bool in_chunk) {
  Cursor body(data, size);
  if (opcode == kChannelOpcode) {
    const auto id = static_cast<std::uint16_t>(body.uint(2));
    body.uint(2);  // schema
    if (body.string() == kNativeTopic) native_channel_ = id;
  } else if (opcode == kMessageOpcode) {
    const auto channel = static_cast<std::uint16_t>(body.uint(2));
    body.uint(4 + 8 + 8);  // sequence, log and publish times
    if (channel != native_channel_) return;
    recording::NativeFrame native;
    const std::size_t n = body.remaining();
    if (!native.ParseFromArray(body.take(n), static_cast<int>(n))) {
      throw Error(ErrorCode::corrupt_payload, path_ + ": a native frame that does not parse");
    }
    pending_.push_back({native.header(),
                        {native.color().begin(), native.color().end()},
                        {native.depth().begin(), native.depth().end()}});
  } else if (opcode == kChunkOpcode) {
    if (in_chunk) throw Error(ErrorCode::corrupt_payload, path_ + ": an MCAP chunk inside a chunk");
    const std::vector<std::uint8_t> records = chunk_records(body);
    Cursor inner(records.data(), records.size());
    while (inner.remaining() > 0) {
      const auto inner_opcode = static_cast<std::uint8_t>(inner.uint(1));
      const std::uint64_t length = inner.uint(8);
      const std::uint8_t* inner_body = inner.take(length);
      take_record(inner_opcode, inner_body, static_cast<std::size_t>(length), true);
    }
  }
}

// Reads records until one gives native frames; false at the end of the data section, or of the file.
bool FrameMcapReader::load_next_chunk() {
  pending_.clear();
  next_pending_ = 0;
  while (true) {
    const auto start = static_cast<std::uint64_t>(in_.tellg());
    std::uint8_t prefix[9];
    in_.read(reinterpret_cast<char*>(prefix), sizeof prefix);
    if (!in_) {
      bytes_lost_ = size_ - start;  // cut inside a record's opcode or length (or a file without a summary)
      return false;
    }
    Cursor head(prefix, sizeof prefix);
    const auto opcode = static_cast<std::uint8_t>(head.uint(1));
    const std::uint64_t length = head.uint(8);
    if (length > kMostRecordBytes) throw Error(ErrorCode::oversized_payload, path_ + ": MCAP record beyond 64 MiB");
    if (length > size_ - start - sizeof prefix) {
      bytes_lost_ = size_ - start;  // the recorder stopped inside this record
      return false;
    }
    if (opcode == kDataEndOpcode) return false;
    std::vector<std::uint8_t> body(static_cast<std::size_t>(length));
    in_.read(reinterpret_cast<char*>(body.data()), static_cast<std::streamsize>(body.size()));
    take_record(opcode, body.data(), body.size(), false);
    if (!pending_.empty()) return true;
  }
}

}  // namespace swoop
