#pragma once
// What stands between the two sockets of one gate connection (zmtp_gate.h): it reads the bytes each side sends
// and says what goes on to the other, or that the peer broke a rule. Passing through, the peer's bytes go on as
// far as a ZmtpInspector allows; ending CURVE (curve_server_session.h), the gate speaks CurveZMQ with the peer and
// plain ZMTP with the ZeroMQ socket behind it, so that the same bounds hold on what the peer sent.

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "zmq/byte_queue.h"
#include "zmq/zmtp_inspector.h"

namespace swoop {

class GateCodec {
 public:
  virtual ~GateCodec() = default;
  // False when the bytes broke a rule (violation() says which): nothing of the peer passes after it.
  virtual bool from_outside(std::span<const std::uint8_t> bytes) = 0;
  virtual bool from_inside(std::span<const std::uint8_t> bytes) = 0;
  // A message has begun and not yet ended: the ZeroMQ socket holds its parts.
  virtual bool mid_message() const = 0;
  // The peer was turned away (a key not allowed): the connection closes once to_outside has left.
  virtual bool refused() const { return false; }
  virtual const std::string& violation() const = 0;

  ByteQueue to_inside, to_outside;
};

// The peer's bytes as they are, within the inspector's bounds; the socket's untouched.
std::unique_ptr<GateCodec> pass_through(const MessageBounds& bounds, ZmtpMechanism mechanism);

}  // namespace swoop
