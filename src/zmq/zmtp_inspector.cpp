#include "zmq/zmtp_inspector.h"

#include <algorithm>
#include <string>
#include <string_view>

namespace swoop {

namespace {

constexpr std::size_t kGreetingBytes = 64;
constexpr std::size_t kMechanismAt = 12, kMechanismBytes = 20, kAsServerAt = 32;
constexpr std::uint8_t kMore = 0x01, kLong = 0x02, kCommand = 0x04;
constexpr std::size_t kCurveHandshakeCommands = 2;

std::string_view mechanism_name(ZmtpMechanism mechanism) {
  return mechanism == ZmtpMechanism::curve ? "CURVE" : "NULL";
}

}  // namespace

bool ZmtpInspector::refuse(std::string why) {
  violation_ = std::move(why);
  return false;
}

// Signature 0xFF, 8 padding bytes, 0x7F; version 3.x; the mechanism's name padded with zeros; as-server 0 or 1;
// filler. (ZMTP 1.0 and 2.0 peers, from libzmq before 4.0, are refused.)
bool ZmtpInspector::greeting_byte(std::uint8_t b) {
  const std::size_t at = greeting_at_++;
  if (at == 0 && b != 0xFF) return refuse("not ZMTP: the greeting does not start with 0xFF");
  if (at == 9 && (b & 0x01) == 0) return refuse("not ZMTP 3: no versioned signature");
  if (at == 10 && b < 3) return refuse("ZMTP " + std::to_string(b) + ".x peer: only ZMTP 3 is spoken");
  if (at >= kMechanismAt && at < kMechanismAt + kMechanismBytes) {
    const std::size_t i = at - kMechanismAt;
    const std::string_view name = mechanism_name(mechanism_);
    const char want = i < name.size() ? name[i] : '\0';
    if (static_cast<char>(b) != want) return refuse("ZMTP mechanism is not " + std::string(name));
  }
  if (at == kAsServerAt && b > 1) return refuse("ZMTP greeting's as-server flag is not 0 or 1");
  if (at + 1 == kGreetingBytes) stage_ = Stage::flags;
  return true;
}

bool ZmtpInspector::flags_byte(std::uint8_t b) {
  if ((b & ~(kMore | kLong | kCommand)) != 0) return refuse("ZMTP frame with unknown flag bits");
  if ((b & kCommand) && (b & kMore)) return refuse("ZMTP command frame marked MORE");
  flags_ = b;
  size_ = 0;
  size_bytes_left_ = (b & kLong) ? 8 : 1;
  stage_ = Stage::size;
  return true;
}

bool ZmtpInspector::size_byte(std::uint8_t b) {
  size_ = (size_ << 8) | b;
  if (--size_bytes_left_ > 0) return true;
  if (!frame_declared()) return false;
  body_left_ = size_;
  if (body_left_ > 0) {
    stage_ = Stage::body;
  } else {
    frame_ended();
  }
  return true;
}

// The whole frame header is in: judged before any byte of it is passed on.
bool ZmtpInspector::frame_declared() {
  if (mechanism_ == ZmtpMechanism::curve) return curve_frame_declared();
  if (flags_ & kCommand) {
    if (size_ > bounds_.max_command_bytes) {
      return refuse("ZMTP command of " + std::to_string(size_) + " bytes (at most " +
                    std::to_string(bounds_.max_command_bytes) + ")");
    }
    return true;
  }
  if (++parts_ > bounds_.max_parts) {
    return refuse("message of more than " + std::to_string(bounds_.max_parts) + " parts");
  }
  if (size_ > bounds_.max_message_bytes - message_bytes_) {
    return refuse("message of more than " + std::to_string(bounds_.max_message_bytes) + " bytes");
  }
  message_bytes_ += static_cast<std::size_t>(size_);
  return true;
}

bool ZmtpInspector::curve_frame_declared() {
  if (handshake_commands_ < kCurveHandshakeCommands) {
    ++handshake_commands_;
    if (!(flags_ & kCommand)) return refuse("CURVE handshake: a message before the handshake's commands");
    if (size_ > bounds_.max_command_bytes) {
      return refuse("CURVE handshake command of " + std::to_string(size_) + " bytes (at most " +
                    std::to_string(bounds_.max_command_bytes) + ")");
    }
    return true;
  }
  if (flags_ & kMore) return refuse("CURVE frame marked MORE (a MESSAGE box carries its flags inside)");
  const std::size_t most = bounds_.max_message_bytes + kCurveMessageOverhead;
  if (size_ > most) {
    return refuse("CURVE message box of " + std::to_string(size_) + " bytes (at most " + std::to_string(most) + ")");
  }
  parts_ = 1;  // one part in flight until its box ends
  return true;
}

// A message ends with the body of its last part: until then its parts are held by the receiver.
void ZmtpInspector::frame_ended() {
  stage_ = Stage::flags;
  if (mechanism_ == ZmtpMechanism::curve || !(flags_ & (kMore | kCommand))) parts_ = message_bytes_ = 0;
}

// A frame header's last byte passes only once the frame is judged, so libzmq never holds a whole header it
// would allocate for; body bytes pass in runs.
std::size_t ZmtpInspector::accept(std::span<const std::uint8_t> bytes) {
  if (!violation_.empty()) return 0;
  std::size_t i = 0;
  while (i < bytes.size()) {
    if (stage_ == Stage::body) {
      const auto run = static_cast<std::size_t>(std::min<std::uint64_t>(body_left_, bytes.size() - i));
      i += run;
      body_left_ -= run;
      if (body_left_ == 0) frame_ended();
      continue;
    }
    const std::uint8_t b = bytes[i];
    const bool ok = stage_ == Stage::greeting ? greeting_byte(b)
                    : stage_ == Stage::flags  ? flags_byte(b)
                                              : size_byte(b);
    if (!ok) return i;
    ++i;
  }
  return i;
}

}  // namespace swoop
