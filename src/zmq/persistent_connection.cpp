#include "zmq/persistent_connection.h"

#include <zmq.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <utility>

namespace swoop {

namespace {

constexpr Milliseconds kFirstReopenGap{100};
constexpr Milliseconds kLongestReopenGap{2000};
constexpr int kWatchedEvents = ZMQ_EVENT_DISCONNECTED | ZMQ_EVENT_HANDSHAKE_SUCCEEDED |
                               ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL | ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL |
                               ZMQ_EVENT_HANDSHAKE_FAILED_AUTH;

std::string unique_monitor_endpoint() {
  static std::atomic<int> next{0};
  return "inproc://swoop-monitor-" + std::to_string(next++);
}

std::string describe(std::uint16_t event, std::uint32_t value) {
  switch (event) {
    case ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL:
      return "ZMTP handshake refused (protocol error " + std::to_string(value) + ")";
    case ZMQ_EVENT_HANDSHAKE_FAILED_AUTH:
      return "ZMTP authentication failed (status " + std::to_string(value) + ")";
    case ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL:
      return "ZMTP handshake failed (" + std::string(zmq_strerror(static_cast<int>(value))) + ")";
    default:
      return "disconnected (the peer closed, went silent past the heartbeat timeout, or broke the protocol)";
  }
}

}  // namespace

PersistentConnection::PersistentConnection(SocketType type, std::string endpoint, const SocketOptions& options,
                                           const std::optional<GateConfig>& gate)
    : type_(type),
      endpoint_(std::move(endpoint)),
      options_(gate && endpoint_.starts_with("tcp://") ? behind_gate(options) : options),
      socket_(type, options_),
      reopen_gap_(kFirstReopenGap) {
  if (gate && endpoint_.starts_with("tcp://")) {
    gate_ = std::make_unique<ZmtpGate>(ZmtpGate::Side::connect, endpoint_, gate_for(*gate, options));
  }
  watch_and_connect();
}

void PersistentConnection::watch_and_connect() {
  const std::string monitor = unique_monitor_endpoint();
  socket_.publish_events(monitor, kWatchedEvents);
  events_.connect(monitor);
  socket_.connect(gate_ ? gate_->internal_endpoint() : endpoint_);
  lost_.clear();
  handshake_since_open_ = false;
  opened_at_ = std::chrono::steady_clock::now();
}

// Monitor messages: 2 bytes event, 4 bytes value (native order), then the endpoint.
void PersistentConnection::read_events() {
  while (auto message = events_.receive(Milliseconds(0))) {
    if (message->empty() || message->front().size() < 6) continue;
    std::uint16_t event = 0;
    std::uint32_t value = 0;
    std::memcpy(&event, message->front().data(), sizeof event);
    std::memcpy(&value, message->front().data() + 2, sizeof value);
    if (event == ZMQ_EVENT_HANDSHAKE_SUCCEEDED) {
      handshake_since_open_ = true;
      reopen_gap_ = kFirstReopenGap;
      continue;
    }
    // Before any handshake, a connection that breaks is one libzmq makes again by itself (a peer not up yet,
    // the gate that found nobody at the far end); a refused handshake, or a loss after one, it may not.
    const bool refused = event == ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL || event == ZMQ_EVENT_HANDSHAKE_FAILED_AUTH;
    if (lost_.empty() && (refused || handshake_since_open_)) lost_ = describe(event, value);
  }
}

std::optional<Multipart> PersistentConnection::receive(Milliseconds timeout) {
  read_events();
  if (!lost_.empty() && std::chrono::steady_clock::now() - opened_at_ >= reopen_gap_) {
    reopens_.push_back("lost: " + lost_ + "; reopened");
    if (!handshake_since_open_) reopen_gap_ = std::min(reopen_gap_ * 2, kLongestReopenGap);
    events_ = ZmqSocket(SocketType::pair);  // the old monitor ends with its socket
    socket_ = ZmqSocket(type_, options_);
    watch_and_connect();
  }
  return socket_.receive(timeout);
}

std::vector<std::string> PersistentConnection::take_reopens() {
  std::vector<std::string> lines = std::exchange(reopens_, {});
  if (gate_) {
    for (std::string& drop : gate_->take_drops()) lines.push_back(std::move(drop));
  }
  return lines;
}

}  // namespace swoop
