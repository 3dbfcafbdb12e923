#pragma once
// One direction of one ZMTP 3.x connection (RFC 23/37), read byte by byte as it
// arrives, before libzmq sees it. libzmq caps each message part (ZMQ_MAXMSGSIZE)
// but not a message: it buffers a multipart message until its last part, and
// allocates each part's declared size as soon as the part's header is in. Here a
// frame header is judged before any byte of it passes: too many parts, too many
// bytes in one message, an oversized command, an unknown flag or a greeting that
// is not ZMTP 3 with the expected mechanism all stop the stream at that byte.
// Under CURVE the peer's two handshake commands (HELLO and INITIATE, or WELCOME
// and READY) are held to the command bound; after them every frame is one
// MESSAGE box holding one part, held to the message bound. The MORE flag travels
// inside the box, so parts are not counted: only a client the server's
// allow-list admitted gets that far.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace swoop {

enum class ZmtpMechanism { null, curve };

// A MESSAGE box around one part: the command name (8 bytes), a nonce (8), the MAC (16), the part's flags (1).
inline constexpr std::size_t kCurveMessageOverhead = 33;

struct MessageBounds {
  std::size_t max_parts = 3;
  std::size_t max_message_bytes = 1u << 20;  // all parts of one message together
  std::size_t max_command_bytes = 4096;      // READY with its metadata, PING, ERROR, SUBSCRIBE
};

class ZmtpInspector {
 public:
  explicit ZmtpInspector(const MessageBounds& bounds, ZmtpMechanism mechanism = ZmtpMechanism::null)
      : bounds_(bounds), mechanism_(mechanism) {}

  // How many of `bytes` may pass on; fewer than given when the stream broke a rule at that byte (see
  // violation(); nothing after it passes, ever).
  std::size_t accept(std::span<const std::uint8_t> bytes);
  const std::string& violation() const { return violation_; }
  // A message has begun and not yet ended: its parts are being held by the receiver.
  bool mid_message() const { return parts_ > 0; }

 private:
  bool greeting_byte(std::uint8_t b);
  bool flags_byte(std::uint8_t b);
  bool size_byte(std::uint8_t b);
  bool frame_declared();
  bool curve_frame_declared();
  void frame_ended();
  bool refuse(std::string why);

  enum class Stage { greeting, flags, size, body };
  MessageBounds bounds_;
  ZmtpMechanism mechanism_;
  std::size_t handshake_commands_ = 0;  // CURVE: seen so far, of the peer's two
  Stage stage_ = Stage::greeting;
  std::size_t greeting_at_ = 0;
  std::uint8_t flags_ = 0;
  int size_bytes_left_ = 0;
  std::uint64_t size_ = 0, body_left_ = 0;
  std::size_t parts_ = 0, message_bytes_ = 0;
  std::string violation_;
};

}  // namespace swoop
