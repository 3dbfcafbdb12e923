#pragma once
// A ZeroMQ socket as a value that closes itself, with every wait bounded: a
// receive takes a timeout and returns nothing when it passes, so no caller can
// block forever on a vanished peer (the original's failure).

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "zmq/zmtp_inspector.h"

namespace swoop {

struct CurveServerEnd;  // zmq/curve_server_session.h

using Multipart = std::vector<std::string>;
using Milliseconds = std::chrono::milliseconds;

enum class SocketType { req, rep, pub, sub, pair };

struct SocketOptions {
  std::size_t max_message_bytes = 64u << 20;  // ZeroMQ drops a peer that sends a larger frame
  int high_water_mark = 2;                    // messages queued per peer before new ones are dropped (pub)
  Milliseconds send_timeout{1000};            // a send that cannot leave in this time fails
  // ZMTP heartbeats: a PING every interval; a peer that sends no whole frame for the timeout after one (gone
  // off the Wi-Fi, stopped, or stalled half-way through a frame) is disconnected. 0 turns them off.
  Milliseconds heartbeat_interval{1000};
  Milliseconds heartbeat_timeout{3000};
  Milliseconds handshake_timeout{3000};  // a connection that has not completed the ZMTP handshake by then is dropped
  // How the socket is secured: the mechanism its handshake speaks (the ZMTP gate holds peers to it) and what
  // sets the socket's options for it (curve/link_security.h's `secured`). Plain text without them.
  ZmtpMechanism mechanism = ZmtpMechanism::null;
  std::function<void(void* zmq_socket)> apply_security;
  // A CURVE server's end: a gate in front of the socket ends CURVE itself with it (zmtp_gate.h).
  std::shared_ptr<const CurveServerEnd> curve_server{};
};

class ZmqSocket {
 public:
  // Throws swoop::Error(socket_error).
  explicit ZmqSocket(SocketType type, const SocketOptions& options = {});
  ~ZmqSocket();
  ZmqSocket(ZmqSocket&& other) noexcept;
  ZmqSocket& operator=(ZmqSocket&& other) noexcept;
  ZmqSocket(const ZmqSocket&) = delete;
  ZmqSocket& operator=(const ZmqSocket&) = delete;

  // "tcp://*:5555", "tcp://127.0.0.1:*" (any free port; see last_endpoint). Throws socket_error.
  void bind(const std::string& endpoint);
  void connect(const std::string& endpoint);
  std::string last_endpoint() const;  // the endpoint actually bound, port included
  // REQ only: a new request may go out before the last one was answered; a late reply to the old one is
  // dropped (ZMQ_REQ_RELAXED + ZMQ_REQ_CORRELATE). The request-id frame lives in the envelope a REP peer
  // echoes, so the peer sees no difference.
  void allow_new_request_before_reply();

  // Throws peer_timeout when the message cannot leave within the send timeout, socket_error otherwise.
  void send(const Multipart& parts);
  // Nothing when no whole message arrived within `timeout` (or a signal interrupted the wait).
  std::optional<Multipart> receive(Milliseconds timeout);

  SocketType type() const { return type_; }
  // Publishes the socket's connection events (ZMQ_EVENT_* bits) on an inproc PAIR endpoint, which
  // persistent_connection.h reads to see a link lost.
  void publish_events(const std::string& inproc_endpoint, int events);

 private:
  void configure(const SocketOptions& options);
  void close();
  void* socket_ = nullptr;
  SocketType type_;
};

// A received part as the decoders take it.
inline std::span<const std::uint8_t> as_bytes(const std::string& part) {
  return {reinterpret_cast<const std::uint8_t*>(part.data()), part.size()};
}

// "tcp://*:5555" -> "tcp://127.0.0.1:5555": where a local peer connects to a bound endpoint.
std::string local_endpoint(const std::string& bound);

}  // namespace swoop
