#pragma once
// Camera frames in MCAP: what `swoop record --mcap` writes and `swoop camera
// --source recording:FILE.mcap` replays. Four channels, each frame on all:
//   /camera/color/compressed  foxglove.CompressedImage: the JPEG as received (no re-encode)
//   /camera/depth/image       foxglove.RawImage 16UC1: the depth, decoded (viewers cannot read RVL)
//   /swoop/frame              swoop.recording.NativeFrame: header and payloads byte for byte
//   /camera/color/camera_info foxglove.CameraCalibration: the frame's intrinsics (the 3D panel's camera)
// and, from `swoop vision --record`, the plans:
//   /swoop/target             foxglove.PoseInFrame in "world": the target each reply sent the bridge (logged when
//                             sent), the grasp yaw as orientation
//   /swoop/estimate           the same type: each planned frame's own estimate (vision/run_recorder.h)
//   /swoop/plan               JSON (vision/run_recorder.h): every planned frame's outcome and stage times
// Log time is the receipt (the plan's end for targets), publish time and timestamps the capture.
//
// With the ROS 2 profile (`--record-profile ros2`), what rosbag2 writes and `ros2 bag play` publishes: profile
// "ros2", CDR messages, "ros2msg" schemas with the full definitions (rosmsg/message_definitions.h):
//   /camera/color/image_raw/compressed      sensor_msgs/CompressedImage: the JPEG as received
//   /camera/aligned_depth_to_color/image_raw sensor_msgs/Image 16UC1 millimetres
//   /camera/color/camera_info               sensor_msgs/CameraInfo
//   /swoop/target (and the plans' topics)   geometry_msgs/PoseStamped ...
// and no native frames: such a file is for ROS 2 tools, not for `swoop camera --source recording:`.

#include <cstdint>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/topic_names.h"  // the topics, also the live view's: a file and a socket look the same
#include "foxglove/foxglove_messages.h"
#include "geometry/frames.h"
#include "rosmsg/qos.h"
#include "rosmsg/ros_messages.h"
#include "wire/frame_message.h"

namespace swoop {

class McapWriter;

enum class RecordProfile { foxglove, ros2 };
// "foxglove" or "ros2"; throws swoop::Error(invalid_argument) for another name.
RecordProfile record_profile_named(const std::string& name);

// A channel of protobuf messages of this schema, its schema added with it.
std::uint16_t add_protobuf_channel(McapWriter& mcap, const MessageSchema& schema, const std::string& topic);
// A channel of CDR messages of this ROS 2 type, its ros2msg schema added with it, and the QoS its messages were
// offered with (the profile's required "offered_qos_profiles": what `ros2 bag play` offers again).
std::uint16_t add_ros2_channel(McapWriter& mcap, const ros2::RosType& type, const std::string& topic,
                               const ros2::Qos& qos);

class FrameMcapWriter {
 public:
  // Throws swoop::Error(unreadable_file).
  explicit FrameMcapWriter(const std::string& path, RecordProfile profile = RecordProfile::foxglove);
  ~FrameMcapWriter();
  // `payloads`: the message as received; `frame`: it decoded. Throws swoop::Error(unreadable_file).
  void write(const FrameMessage& payloads, const DecodedFrame& frame, std::int64_t received_ns);
  // A target about frame `sequence` (captured at capture_ns), logged at log_ns, on /swoop/target or on a pose
  // channel of add_pose_channel (PoseInFrame, or PoseStamped, in "world", stamped and published at the capture).
  void write_target(std::uint64_t sequence, std::int64_t capture_ns, std::int64_t log_ns,
                    const Position<WorldFrame>& target, double yaw_rad);
  std::uint16_t add_pose_channel(const std::string& topic);
  void write_pose(std::uint16_t channel, std::uint64_t sequence, std::int64_t capture_ns, std::int64_t log_ns,
                  const Position<WorldFrame>& target, double yaw_rad);
  void close();  // the summary and footer; throws swoop::Error(unreadable_file)
  std::size_t frames_written() const { return frames_; }
  McapWriter& mcap() { return *mcap_; }  // for a caller's channels of its own

 private:
  void write_ros2(const FrameMessage& payloads, const DecodedFrame& frame, std::uint64_t log_ns);

  RecordProfile profile_;
  std::unique_ptr<McapWriter> mcap_;
  std::uint16_t color_ = 0, depth_ = 0, native_ = 0, calibration_ = 0, target_ = 0;
  std::size_t frames_ = 0;
};

// The native frames of such a file, in order, read chunk by chunk from the start (no index needed, so a file
// whose recorder was killed replays up to its last whole chunk).
class FrameMcapReader {
 public:
  // Throws swoop::Error: file_not_found, unsupported_format (not an MCAP file).
  explicit FrameMcapReader(const std::string& path);
  ~FrameMcapReader();
  // The next frame; nothing at the end. Throws swoop::Error: corrupt_payload (a record or chunk that does not
  // parse, a chunk failing its CRC, a chunk inside a chunk), oversized_payload (a record or chunk beyond 64 MiB),
  // unsupported_format (a file without native frames, such as one of the ROS 2 profile).
  std::optional<FrameMessage> next();
  void rewind();
  // After the end: bytes after the last whole record (a recording cut short), 0 for a file closed properly.
  std::uint64_t bytes_lost() const { return bytes_lost_; }

 private:
  bool load_next_chunk();
  void take_record(std::uint8_t opcode, const std::uint8_t* data, std::size_t size, bool in_chunk);

  std::string path_;
  std::ifstream in_;
  std::uint64_t size_ = 0, bytes_lost_ = 0;
  std::optional<std::uint16_t> native_channel_;
  std::vector<FrameMessage> pending_;  // frames of the chunk being read
  std::size_t next_pending_ = 0;
};

}  // namespace swoop
