#include "wire/detection_message.h"

#include <cmath>

#include "core/error.h"
#include "vision_detection.pb.h"

namespace swoop {

namespace {

constexpr std::size_t kMaxMessageBytes = 1024;

std::string serialise(const Vision::Detection& message) {
  std::string bytes;
  message.SerializeToString(&bytes);
  return bytes;
}

// The original set x, y, z and confidence explicitly even when zero; proto2 then writes them.
std::string zeros_with_label(const char* label) {
  Vision::Detection message;
  message.set_x(0.0f);
  message.set_y(0.0f);
  message.set_z(0.0f);
  message.set_label(label);
  message.set_confidence(0.0f);
  return serialise(message);
}

Vision::Detection parse(std::span<const std::uint8_t> bytes) {
  if (bytes.size() > kMaxMessageBytes) {
    throw Error(ErrorCode::oversized_payload, "Detection message of " + std::to_string(bytes.size()) + " bytes");
  }
  Vision::Detection message;
  if (!message.ParseFromArray(bytes.data(), static_cast<int>(bytes.size()))) {
    throw Error(ErrorCode::corrupt_payload, "not a Vision.Detection message");
  }
  return message;
}

}  // namespace

std::string encode_target(const Position<WorldFrame>& target, double grasp_yaw_deg, const std::string& label,
                          float confidence) {
  Vision::Detection message;
  message.set_x(static_cast<float>(target.metres.x()));
  message.set_y(static_cast<float>(target.metres.y()));
  message.set_z(static_cast<float>(target.metres.z()));
  message.set_yaw(static_cast<float>(grasp_yaw_deg));
  message.set_label(label);
  message.set_confidence(confidence);
  return serialise(message);
}

std::string encode_nothing() { return zeros_with_label("Nothing"); }
std::string encode_closing() { return zeros_with_label("closing"); }

std::string encode_pose(const DronePose& pose) {
  Vision::Detection message;
  message.set_x(static_cast<float>(pose.position_m.x()));
  message.set_y(static_cast<float>(pose.position_m.y()));
  message.set_z(static_cast<float>(pose.position_m.z()));
  message.set_roll(static_cast<float>(pose.attitude.roll_rad));
  message.set_pitch(static_cast<float>(pose.attitude.pitch_rad));
  message.set_yaw(static_cast<float>(pose.attitude.yaw_rad));
  return serialise(message);
}

DronePose decode_pose(std::span<const std::uint8_t> bytes) {
  const Vision::Detection m = parse(bytes);
  const std::pair<bool, const char*> present[] = {{m.has_x(), "x"},         {m.has_y(), "y"},
                                                  {m.has_z(), "z"},         {m.has_roll(), "roll"},
                                                  {m.has_pitch(), "pitch"}, {m.has_yaw(), "yaw"}};
  for (const auto& [has, name] : present) {
    if (!has) throw Error(ErrorCode::corrupt_payload, std::string("pose message lacks '") + name + "'");
  }
  DronePose pose;
  pose.position_m = {m.x(), m.y(), m.z()};
  pose.attitude = {m.roll(), m.pitch(), m.yaw()};
  if (!pose.position_m.allFinite() || !std::isfinite(pose.attitude.roll_rad) ||
      !std::isfinite(pose.attitude.pitch_rad) || !std::isfinite(pose.attitude.yaw_rad)) {
    throw Error(ErrorCode::corrupt_payload, "pose message holds a value that is not finite");
  }
  return pose;
}

BridgeReply decode_reply(std::span<const std::uint8_t> bytes) {
  const Vision::Detection m = parse(bytes);
  if (!m.has_label()) throw Error(ErrorCode::corrupt_payload, "reply message lacks 'label'");
  BridgeReply reply;
  reply.target = {{m.x(), m.y(), m.z()}};
  reply.yaw_deg = m.yaw();
  reply.label = m.label();
  reply.confidence = m.confidence();
  return reply;
}

}  // namespace swoop
