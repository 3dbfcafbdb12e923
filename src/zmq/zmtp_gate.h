#pragma once
// A TCP front for a ZeroMQ socket that talks to the network. libzmq bounds each
// message part but not a message, and allocates a part's declared size as soon
// as its header is in: a peer can make the process hold whatever it sends.
// The gate owns the network side instead: it accepts (or makes) the TCP
// connections and passes the peer's bytes on to the ZeroMQ socket, over a
// private unix socket, only as far as a ZmtpInspector allows; it drops a
// connection at the first byte over the bounds, when a message has stalled
// half-way for longer than stall_timeout, and beyond max_connections. The
// ZeroMQ socket's own bytes pass untouched. For a CURVE server the gate ends
// CURVE itself (curve_server_session.h) and the socket behind it speaks plain
// ZMTP, so the bounds hold on the plaintext. One thread, poll(), bounded
// queues: a peer can make the process hold at most max_connections x (two
// queues of 256 KiB + max_message_bytes), and under CURVE two boxes more.

#include <netinet/in.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "zmq/curve_server_session.h"
#include "zmq/zmq_socket.h"
#include "zmq/zmtp_inspector.h"

namespace swoop {

struct GateConfig {
  MessageBounds bounds;
  ZmtpMechanism mechanism = ZmtpMechanism::null;  // GuardedListener and PersistentConnection take their socket's
  int max_connections = 4;                        // a camera needs one (two for imagezmq REQ); the bridge one
  Milliseconds stall_timeout{5000};               // a message begun and not finished by then: dropped
  Milliseconds connect_timeout{3000};             // connect side: a TCP connection not made by then is given up
  // At the limit, a connection without a message for this long is closed to admit a new one.
  Milliseconds idle_before_eviction{1000};
  // Listen side: new connections one source address may open (a token bucket); beyond, each is closed at accept,
  // before any handshake costs a cycle (a flood of CURVE HELLOs costs the server a core). A camera reconnects about
  // once a second at worst.
  double connections_per_s = 20.0;
  double connection_burst = 40.0;
  // The CURVE server's end, when this gate ends CURVE for the socket behind it (which then speaks NULL).
  std::shared_ptr<const CurveServerEnd> curve_server{};
};

class ZmtpGate {
 public:
  enum class Side {
    listen,   // binds the TCP endpoint; each connection goes on to the ZeroMQ socket bound at internal_endpoint()
    connect,  // the ZeroMQ socket connects to internal_endpoint(); each of its connections goes on to the TCP endpoint
  };
  // tcp_endpoint: "tcp://*:5555", "tcp://127.0.0.1:*", "tcp://drone.local:2222" (IPv4).
  // Throws swoop::Error(socket_error) for an endpoint that cannot be used.
  ZmtpGate(Side side, const std::string& tcp_endpoint, const GateConfig& config);
  ~ZmtpGate();
  ZmtpGate(const ZmtpGate&) = delete;
  ZmtpGate& operator=(const ZmtpGate&) = delete;

  const std::string& internal_endpoint() const { return internal_endpoint_; }  // "ipc://@swoop-gate-..."
  std::string tcp_endpoint() const;                                            // the port resolved
  // One line per connection dropped or refused since the last call (at most kMaxPendingDrops between calls).
  std::vector<std::string> take_drops();
  static constexpr std::size_t kMaxPendingDrops = 64;

 private:
  struct Connection;
  void serve();
  void admit();
  bool within_rate(std::uint32_t source);
  void note_over_rate(const in_addr& source);
  void evict_the_idlest();
  bool pump(Connection& c);
  void drop(Connection& c, const std::string& why);
  void note(std::string line);
  std::vector<std::uint8_t> scratch_ = std::vector<std::uint8_t>(256u << 10);  // one read's bytes, any connection

  Side side_;
  GateConfig config_;
  std::string host_;
  int port_ = 0;
  sockaddr_in far_end_{};  // connect side: resolved once, not on every attempt of libzmq's
  std::string internal_name_, internal_endpoint_;
  int listener_ = -1;
  std::vector<Connection> connections_;
  // Tokens refilled at `rate` a second up to `burst`.
  struct TokenBucket {
    double tokens;
    std::chrono::steady_clock::time_point at;
    double level(double rate, double burst, std::chrono::steady_clock::time_point now) const;
    bool take(double rate, double burst, std::chrono::steady_clock::time_point now);  // one, when there is one
  };
  std::unordered_map<std::uint32_t, TokenBucket> sources_;  // the gate thread's
  // Drops said: a flood of bad handshakes would otherwise write a line each (the rest are counted in the next).
  TokenBucket drop_lines_{kDropLinesBurst, {}};
  std::uint64_t drops_unsaid_ = 0;
  static constexpr double kDropLinesBurst = 10.0, kDropLinesPerS = 1.0;
  std::uint64_t over_rate_ = 0, over_rate_said_ = 0;  // connections refused for it; when last said
  std::chrono::steady_clock::time_point over_rate_said_at_{};
  std::mutex mutex_;  // drops_
  std::vector<std::string> drops_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// The gate's configuration for a socket with these options: its bounds, and the ZMTP mechanism its security speaks.
GateConfig gate_for(const GateConfig& gate, const SocketOptions& options);
// The options of a socket a gate fronts: when the gate ends CURVE, the socket speaks NULL to it.
SocketOptions behind_gate(SocketOptions options);

// A ZeroMQ socket bound behind a gate when its endpoint is TCP; bound directly otherwise (ipc and inproc
// peers are this machine's own).
class GuardedListener {
 public:
  // Throws swoop::Error(socket_error) for an endpoint that cannot be bound.
  GuardedListener(SocketType type, const std::string& endpoint, const GateConfig& gate,
                  const SocketOptions& options = {});
  ZmqSocket& socket() { return socket_; }
  std::string endpoint() const { return gate_ ? gate_->tcp_endpoint() : socket_.last_endpoint(); }
  std::vector<std::string> take_drops() { return gate_ ? gate_->take_drops() : std::vector<std::string>{}; }

 private:
  std::unique_ptr<ZmtpGate> gate_;
  ZmqSocket socket_;
};

// A REQ peer's message starts with its envelope: a request id (with ZMQ_REQ_CORRELATE) and an empty delimiter.
inline constexpr std::size_t kReqEnvelopeParts = 2;

// What a frame link's message may hold: `parts` parts, within three times a raw BGR image of the largest
// camera (a JPEG at quality 100 or a PNG of noisy depth stays below that), plus 64 KiB of headers.
MessageBounds frame_message_bounds(std::size_t parts, int max_width_px, int max_height_px);

}  // namespace swoop
