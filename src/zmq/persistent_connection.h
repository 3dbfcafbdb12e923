#pragma once
// A socket that connects out to one peer and stays connected. ZeroMQ reconnects
// a connection that broke, but not one it dropped for a protocol error (a frame
// over the size cap, something that is not ZeroMQ listening on the port, a peer
// of the wrong socket type): libzmq then forgets the endpoint for good and the
// link is dead without a word. This socket watches its connection events and,
// when a handshake is refused or an established connection is lost, closes and
// reopens itself, waiting longer between reopens while they keep failing; each
// reopen is described for the owner to log and count.

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "zmq/zmq_socket.h"
#include "zmq/zmtp_gate.h"

namespace swoop {

class PersistentConnection {
 public:
  // With a gate, a TCP peer's bytes pass through a ZmtpGate (zmtp_gate.h) that bounds whole messages.
  // Throws swoop::Error(socket_error) for an endpoint that cannot be used.
  PersistentConnection(SocketType type, std::string endpoint, const SocketOptions& options,
                       const std::optional<GateConfig>& gate = std::nullopt);

  // Reopens first when the peer was lost, then waits as ZmqSocket::receive. A REP answers with send after
  // each request received, before its next receive.
  std::optional<Multipart> receive(Milliseconds timeout);
  void send(const Multipart& parts) { socket_.send(parts); }

  // What lost the peer, one line per reopen (and per connection the gate dropped) since the last call.
  std::vector<std::string> take_reopens();
  const std::string& endpoint() const { return endpoint_; }

 private:
  void watch_and_connect();
  void read_events();

  SocketType type_;
  std::string endpoint_;
  SocketOptions options_;
  std::unique_ptr<ZmtpGate> gate_;
  ZmqSocket socket_;
  ZmqSocket events_{SocketType::pair};
  std::string lost_;  // why the peer was lost, empty while it is not
  bool handshake_since_open_ = false;
  Milliseconds reopen_gap_;
  std::chrono::steady_clock::time_point opened_at_;
  std::vector<std::string> reopens_;
};

}  // namespace swoop
