#pragma once
// ZeroMQ guide's "lazy pirate" REQ side: every request waits a bounded time
// for its reply; on silence the socket is closed and reopened, because a REQ
// socket that lost its reply can never send again. A bound REQ (the bridge's)
// keeps its socket, and so its port, and is reset instead by ZeroMQ's relaxed,
// correlated requests: a late reply to the abandoned request is dropped either way.
// The next request is a fresh one (a fresh frame, a fresh pose): resending the
// old one would act on stale data.

#include <string>

#include "zmq/zmq_socket.h"

namespace swoop {

enum class EndpointRole { bind, connect };

struct PeerEndpoint {
  std::string address;  // "tcp://127.0.0.1:5555", or "tcp://*:2222" to bind
  EndpointRole role = EndpointRole::connect;
};

class LazyPirateClient {
 public:
  // Throws swoop::Error(socket_error) when the endpoint cannot be bound or connected.
  LazyPirateClient(PeerEndpoint peer, Milliseconds reply_timeout, const SocketOptions& options = {});

  // The reply, or nothing after the timeout (the socket is then reopened).
  std::optional<Multipart> request(const Multipart& parts);

  int reopen_count() const { return reopen_count_; }  // requests abandoned for silence
  std::string endpoint() const { return socket_.last_endpoint(); }

 private:
  void open();
  void reset();

  PeerEndpoint peer_;
  Milliseconds reply_timeout_;
  SocketOptions options_;
  ZmqSocket socket_{SocketType::req};
  int reopen_count_ = 0;
};

}  // namespace swoop
