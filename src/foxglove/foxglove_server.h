#pragma once
// A Foxglove WebSocket protocol server (foxglove_protocol.h), so Foxglove
// and Lichtblick connect to swoop unchanged: serverInfo and advertise on
// connect, subscribe / unsubscribe, binary message data (opcode 1, subscription
// id, nanosecond timestamp, payload), status messages for requests it refuses.
// Plain HTTP on the same port serves one page of the caller's (GET /).
//
// One thread of its own runs every connection (Boost.Beast over Asio). Nothing a
// viewer does reaches the caller's threads: publish() only hands the message
// over; each viewer has a bounded queue (the oldest message dropped, counted),
// its requests are capped in size, a silent viewer is closed after pings go
// unanswered, and viewers and handshakes are capped apart (slow handshakes
// cannot keep a viewer out; an idle viewer makes way for a new one).

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/endpoints.h"
#include "foxglove/foxglove_protocol.h"

namespace swoop {

struct FoxgloveServerConfig {
  std::string endpoint = kDefaultViewEndpoint;  // host:port; port 0 picks a free one
  std::string name = "swoop";                   // serverInfo's name
  std::string page_html;                        // served at GET /; empty: 404
  // Origins whose pages may connect besides the server's own (origin_may_connect): "https://app.foxglove.dev".
  std::vector<std::string> allowed_origins;
  // Non-empty: a viewer's upgrade must carry it ("ws://host:port/?token=...", carries_view_token), or is refused
  // (HTTP 401). The page, which holds no secret, is served to anyone and passes on the token of its own address.
  std::string token;
  // Viewers after their handshake; at the cap the idlest viewer that subscribes to nothing makes room for a new one,
  // else the new one is refused (HTTP 503).
  std::size_t max_viewers = 8;
  // Connections before they are viewers (an HTTP request, a WebSocket handshake); at the cap the oldest is closed.
  std::size_t max_handshakes = 8;
  std::size_t queue_messages = 8;               // per viewer, messages waiting to be written; then the oldest goes
  std::size_t max_request_bytes = 64 * 1024;    // a viewer's text message; a longer one closes its connection
  double handshake_timeout_s = 5.0;             // HTTP request and WebSocket handshake
  double idle_timeout_s = 10.0;                 // no byte from a viewer for this long (pings unanswered): closed
  std::function<void(const std::string&)> log;  // connections and refusals, from the server's thread; may be empty
};

struct FoxgloveServerCounters {
  std::uint64_t viewers_connected = 0;  // WebSocket handshakes completed
  std::uint64_t viewers_now = 0;        // open now
  // over a cap (or closed to make room), wrong subprotocol, foreign origin, no token, bad HTTP
  std::uint64_t connections_refused = 0;
  std::uint64_t requests_refused = 0;  // viewer messages answered with an error status
  std::uint64_t messages_sent = 0;     // message data written to viewers
  std::uint64_t messages_dropped = 0;  // message data dropped: a viewer's queue was full
  std::uint64_t pages_served = 0;
};

class FoxgloveServer {
 public:
  // Binds at once: throws swoop::Error(socket_error) for an endpoint it cannot listen on, and
  // Error(invalid_argument) for one it cannot parse.
  FoxgloveServer(FoxgloveServerConfig config, std::vector<FoxgloveChannel> channels);
  ~FoxgloveServer();  // closes every connection
  FoxgloveServer(const FoxgloveServer&) = delete;
  FoxgloveServer& operator=(const FoxgloveServer&) = delete;

  std::uint16_t port() const;
  // Whether any viewer subscribes to the channel now: a caller encodes nothing for a channel nobody reads.
  bool has_subscribers(ChannelId channel) const;
  // To every viewer subscribed to the channel, stamped with `timestamp_ns`. Never blocks; thread-safe.
  // The payload is shared by every viewer's queue, never copied.
  using Payload = std::vector<std::uint8_t>;
  void publish(ChannelId channel, std::uint64_t timestamp_ns, Payload payload);
  FoxgloveServerCounters counters() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swoop
