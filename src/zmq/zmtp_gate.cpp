#include "zmq/zmtp_gate.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstddef>
#include <cstring>
#include <utility>

#include "core/error.h"
#include "core/host_port.h"
#include "zmq/curve_server_session.h"

namespace swoop {

namespace {

using SteadyClock = std::chrono::steady_clock;
constexpr std::size_t kBufferBytes = 256u << 10;
constexpr int kPollMs = 50;

// Closes `fd` and throws with the errno the failed call left (close may change it).
[[noreturn]] void close_and_fail(int fd, const std::string& what) {
  const int error = errno;
  ::close(fd);
  throw Error(ErrorCode::socket_error, what + ": " + std::strerror(error));
}

// False when the descriptor refuses (it is then useless: the caller closes it).
bool set_nonblocking(int fd) {
  const int flags = ::fcntl(fd, F_GETFL);
  return flags >= 0 && ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) == 0;
}

// A socket, or a named error: out of descriptors is the usual reason.
int open_socket(int family, const std::string& what) {
  const int fd = ::socket(family, SOCK_STREAM, 0);
  if (fd < 0) throw Error(ErrorCode::socket_error, what + ": no socket: " + std::strerror(errno));
  return fd;
}

// "tcp://HOST:PORT" with HOST "*", an IPv4 address or a name, PORT a number or "*" (any free one).
HostPort split_tcp(const std::string& endpoint) {
  const std::string scheme = "tcp://";
  const auto parsed = endpoint.starts_with(scheme) ? parse_host_port(endpoint.substr(scheme.size())) : std::nullopt;
  if (!parsed) throw Error(ErrorCode::socket_error, "not a tcp://HOST:PORT endpoint: " + endpoint);
  return *parsed;
}

sockaddr_in ipv4_address(const std::string& host, int port) {
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  if (host == "*") {
    address.sin_addr.s_addr = htonl(INADDR_ANY);
    return address;
  }
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (::getaddrinfo(host.c_str(), nullptr, &hints, &found) != 0 || !found) {
    throw Error(ErrorCode::socket_error, "cannot resolve " + host);
  }
  address.sin_addr = reinterpret_cast<sockaddr_in*>(found->ai_addr)->sin_addr;
  ::freeaddrinfo(found);
  return address;
}

// Abstract unix socket names (Linux): nothing in the file system, gone with the process.
std::pair<sockaddr_un, socklen_t> unix_address(const std::string& name) {
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  const std::size_t length = std::min(name.size(), sizeof address.sun_path - 2);  // what fits is the name
  std::memcpy(address.sun_path + 1, name.data(), length);
  return {address, static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + 1 + length)};
}

std::string unique_name() {
  static std::atomic<int> next{0};
  return "swoop-gate-" + std::to_string(::getpid()) + "-" + std::to_string(next++);
}

std::string address_text(const in_addr& address) {
  char text[INET_ADDRSTRLEN] = {};
  ::inet_ntop(AF_INET, &address, text, sizeof text);
  return text;
}

std::string peer_of(int fd) {
  sockaddr_in address{};
  socklen_t size = sizeof address;
  if (::getpeername(fd, reinterpret_cast<sockaddr*>(&address), &size) != 0 || address.sin_family != AF_INET) {
    return "a peer";
  }
  return address_text(address.sin_addr) + ":" + std::to_string(ntohs(address.sin_port));
}

enum class Io { ok, ended, broke };

bool would_block() { return errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR; }

// Reads what `fd` has, up to the scratch buffer's size, and hands it to `feed` (false: the bytes broke a rule).
template <class Feed>
Io read_into(int fd, std::vector<std::uint8_t>& scratch, Feed&& feed) {
  const ssize_t n = ::recv(fd, scratch.data(), scratch.size(), 0);
  if (n == 0) return Io::ended;
  if (n < 0) return would_block() ? Io::ok : Io::ended;
  return feed(std::span<const std::uint8_t>(scratch.data(), static_cast<std::size_t>(n))) ? Io::ok : Io::broke;
}

Io write_from(int fd, ByteQueue& q) {
  if (q.empty()) return Io::ok;
  const ssize_t n = ::send(fd, q.front().data(), q.size(), MSG_NOSIGNAL);
  if (n < 0) return would_block() ? Io::ok : Io::ended;
  q.consume(static_cast<std::size_t>(n));
  return Io::ok;
}

// A side is read while what it sent has not piled up for the other: no peer makes the gate hold more.
bool has_room(const ByteQueue& q) { return q.size() < kBufferBytes; }

std::unique_ptr<GateCodec> codec_for(const GateConfig& config) {
  if (config.curve_server) return std::make_unique<CurveServerSession>(config.curve_server, config.bounds);
  return pass_through(config.bounds, config.mechanism);
}

}  // namespace

struct ZmtpGate::Connection {
  int outside = -1, inside = -1;
  bool reaching_out = false;  // connect side: the TCP connection is still being made
  std::unique_ptr<GateCodec> codec;
  bool in_message = false;
  SteadyClock::time_point message_since;
  SteadyClock::time_point admitted_at = SteadyClock::now();
  SteadyClock::time_point last_message = admitted_at;  // admitted, or its last message ended
  std::string peer;
  bool closed = false;

  explicit Connection(const GateConfig& config) : codec(codec_for(config)) {}
  void close() {
    if (outside >= 0) ::close(outside);
    if (inside >= 0) ::close(inside);
    outside = inside = -1;
    closed = true;
  }
};

GuardedListener::GuardedListener(SocketType type, const std::string& endpoint, const GateConfig& gate,
                                 const SocketOptions& options)
    : socket_(type, endpoint.starts_with("tcp://") ? behind_gate(options) : options) {
  if (!endpoint.starts_with("tcp://")) {
    socket_.bind(endpoint);
    return;
  }
  gate_ = std::make_unique<ZmtpGate>(ZmtpGate::Side::listen, endpoint, gate_for(gate, options));
  socket_.bind(gate_->internal_endpoint());
}

GateConfig gate_for(const GateConfig& gate, const SocketOptions& options) {
  GateConfig config = gate;
  config.mechanism = options.mechanism;
  config.curve_server = options.curve_server;
  return config;
}

SocketOptions behind_gate(SocketOptions options) {
  if (options.curve_server) {
    options.mechanism = ZmtpMechanism::null;
    options.apply_security = nullptr;
    options.curve_server = nullptr;
  }
  return options;
}

MessageBounds frame_message_bounds(std::size_t parts, int max_width_px, int max_height_px) {
  MessageBounds bounds;
  bounds.max_parts = parts;
  bounds.max_message_bytes =
      9u * static_cast<std::size_t>(max_width_px) * static_cast<std::size_t>(max_height_px) + (64u << 10);
  return bounds;
}

ZmtpGate::ZmtpGate(Side side, const std::string& tcp_endpoint, const GateConfig& config)
    : side_(side), config_(config), internal_name_(unique_name()), internal_endpoint_("ipc://@" + internal_name_) {
  const HostPort at = split_tcp(tcp_endpoint);
  host_ = at.host;
  port_ = at.port;
  if (side == Side::listen) {
    const sockaddr_in address = ipv4_address(host_, port_);
    listener_ = open_socket(AF_INET, "cannot bind " + tcp_endpoint);
    const int yes = 1;
    ::setsockopt(listener_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    if (::bind(listener_, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0 ||
        ::listen(listener_, 64) != 0) {
      close_and_fail(listener_, "cannot bind " + tcp_endpoint);
    }
  } else {
    if (port_ == 0) throw Error(ErrorCode::socket_error, "cannot connect to a port '*': " + tcp_endpoint);
    far_end_ = ipv4_address(host_, port_);  // a name that does not resolve fails here, not silently later
    const auto [address, size] = unix_address(internal_name_);
    listener_ = open_socket(AF_UNIX, "cannot open the gate's inside for " + tcp_endpoint);
    if (::bind(listener_, reinterpret_cast<const sockaddr*>(&address), size) != 0 || ::listen(listener_, 16) != 0) {
      close_and_fail(listener_, "cannot open the gate's inside for " + tcp_endpoint);
    }
  }
  if (!set_nonblocking(listener_)) close_and_fail(listener_, "cannot make the gate's listener non-blocking");
  thread_ = std::thread([this] { serve(); });
}

ZmtpGate::~ZmtpGate() {
  stop_ = true;
  thread_.join();
  for (Connection& c : connections_) c.close();
  ::close(listener_);
}

std::string ZmtpGate::tcp_endpoint() const {
  if (side_ == Side::connect) return "tcp://" + host_ + ":" + std::to_string(port_);
  sockaddr_in address{};
  socklen_t size = sizeof address;
  ::getsockname(listener_, reinterpret_cast<sockaddr*>(&address), &size);
  char text[INET_ADDRSTRLEN] = {};
  ::inet_ntop(AF_INET, &address.sin_addr, text, sizeof text);
  return "tcp://" + std::string(text) + ":" + std::to_string(ntohs(address.sin_port));
}

std::vector<std::string> ZmtpGate::take_drops() {
  const std::lock_guard lock(mutex_);
  return std::exchange(drops_, {});
}

void ZmtpGate::note(std::string line) {
  const std::lock_guard lock(mutex_);
  if (drops_.size() < kMaxPendingDrops) drops_.push_back(std::move(line));
}

void ZmtpGate::drop(Connection& c, const std::string& why) {
  c.close();
  if (!drop_lines_.take(kDropLinesPerS, kDropLinesBurst, SteadyClock::now())) {
    ++drops_unsaid_;
    return;
  }
  std::string line = "connection from " + c.peer + " dropped: " + why;
  if (drops_unsaid_ > 0) line += " (and " + std::to_string(std::exchange(drops_unsaid_, 0)) + " more since, unsaid)";
  note(std::move(line));
}

double ZmtpGate::TokenBucket::level(double rate, double burst, SteadyClock::time_point now) const {
  return std::min(burst, tokens + rate * std::chrono::duration<double>(now - at).count());
}

bool ZmtpGate::TokenBucket::take(double rate, double burst, SteadyClock::time_point now) {
  tokens = level(rate, burst, now);
  at = now;
  if (tokens < 1.0) return false;
  tokens -= 1.0;
  return true;
}

// At the limit, the connection whose last message is oldest makes room, if it has been idle for a while: a few
// idle peers (they answer heartbeats, so nothing else ends them) cannot lock the camera out.
void ZmtpGate::evict_the_idlest() {
  const auto idlest = std::min_element(connections_.begin(), connections_.end(),
                                       [](const auto& a, const auto& b) { return a.last_message < b.last_message; });
  if (idlest == connections_.end()) return;
  const auto idle = SteadyClock::now() - idlest->last_message;
  if (idle < config_.idle_before_eviction) return;
  drop(*idlest, "idle for " + std::to_string(std::chrono::duration_cast<Milliseconds>(idle).count()) +
                    " ms, closed to admit a new connection");
  connections_.erase(idlest);
}

// One token a connection, refilled at connections_per_s up to the burst. A bucket that has refilled holds no
// state worth keeping: those go when the map grows, so many sources cannot grow it without bound.
bool ZmtpGate::within_rate(std::uint32_t source) {
  const auto now = SteadyClock::now();
  const double rate = config_.connections_per_s, burst = config_.connection_burst;
  if (sources_.size() > 4096) {
    std::erase_if(sources_, [&](const auto& entry) { return entry.second.level(rate, burst, now) >= burst; });
  }
  return sources_.try_emplace(source, TokenBucket{burst, now}).first->second.take(rate, burst, now);
}

// Said once in ten seconds at most, with the count, so a flood cannot flood the log either.
void ZmtpGate::note_over_rate(const in_addr& source) {
  ++over_rate_;
  if (SteadyClock::now() - over_rate_said_at_ < std::chrono::seconds(10)) return;
  note("connections from " + address_text(source) + " beyond " +
       std::to_string(static_cast<int>(config_.connections_per_s)) + " a second refused at accept (" +
       std::to_string(over_rate_ - over_rate_said_) + " since last said, " + std::to_string(over_rate_) + " in all)");
  over_rate_said_ = over_rate_;
  over_rate_said_at_ = SteadyClock::now();
}

// A new connection on the listening side: paired with its other half, or closed at once.
void ZmtpGate::admit() {
  sockaddr_in from{};  // the connect side's listener is a unix one: its peer is not read
  socklen_t from_size = sizeof from;
  const int fd = ::accept(listener_, reinterpret_cast<sockaddr*>(&from), &from_size);
  if (fd >= 0 && side_ == Side::listen && !within_rate(from.sin_addr.s_addr)) {
    ::close(fd);
    note_over_rate(from.sin_addr);
    return;
  }
  if (fd < 0) {
    // Out of descriptors (the process's, not the gate's): the listener stays readable; waiting a poll period
    // keeps this thread from spinning until one frees.
    if (errno == EMFILE || errno == ENFILE) std::this_thread::sleep_for(std::chrono::milliseconds(kPollMs));
    return;
  }
  if (!set_nonblocking(fd)) {
    ::close(fd);
    return;
  }
  if (static_cast<int>(connections_.size()) >= config_.max_connections) evict_the_idlest();
  const auto open = static_cast<int>(connections_.size());
  if (open >= config_.max_connections) {
    ::close(fd);
    note("connection refused: " + std::to_string(open) + " open, the limit");
    return;
  }
  Connection c(config_);
  if (side_ == Side::listen) {
    c.outside = fd;
    c.peer = peer_of(fd);
    const auto [address, size] = unix_address(internal_name_);
    c.inside = ::socket(AF_UNIX, SOCK_STREAM, 0);
    if (c.inside < 0 || ::connect(c.inside, reinterpret_cast<const sockaddr*>(&address), size) != 0) {
      drop(c, "the ZeroMQ socket behind the gate is not open");
      return;
    }
  } else {
    c.inside = fd;
    c.peer = host_ + ":" + std::to_string(port_);
    c.outside = ::socket(AF_INET, SOCK_STREAM, 0);
    if (c.outside < 0 || !set_nonblocking(c.outside)) {
      c.close();  // out of descriptors: libzmq tries again
      return;
    }
    if (::connect(c.outside, reinterpret_cast<const sockaddr*>(&far_end_), sizeof far_end_) != 0 &&
        errno != EINPROGRESS) {
      c.close();  // nobody listens: libzmq tries again, as it would without the gate
      return;
    }
    c.reaching_out = true;
  }
  if (!set_nonblocking(c.inside)) {
    drop(c, "the gate's inside refused non-blocking mode");
    return;
  }
  connections_.push_back(std::move(c));
}

// Moves what can move; false when the connection ended.
bool ZmtpGate::pump(Connection& c) {
  if (c.reaching_out) {
    // A far end that drops the SYNs would keep the connect pending for minutes: given up with libzmq's
    // handshake (which ends the inside then), so the next attempt finds a slot.
    if (SteadyClock::now() - c.admitted_at > config_.connect_timeout) return false;
    int error = 0;
    socklen_t size = sizeof error;
    pollfd item{c.outside, POLLOUT, 0};
    if (::poll(&item, 1, 0) <= 0) return true;
    if (::getsockopt(c.outside, SOL_SOCKET, SO_ERROR, &error, &size) != 0 || error != 0) return false;
    c.reaching_out = false;
  }
  GateCodec& codec = *c.codec;
  const Io from_outside = has_room(codec.to_inside)
                              ? read_into(c.outside, scratch_, [&](auto b) { return codec.from_outside(b); })
                              : Io::ok;
  const Io from_inside = from_outside != Io::broke && has_room(codec.to_outside)
                             ? read_into(c.inside, scratch_, [&](auto b) { return codec.from_inside(b); })
                             : Io::ok;
  if (from_outside == Io::broke || from_inside == Io::broke) {
    drop(c, codec.violation());
    return false;
  }
  if (from_inside == Io::ended && c.in_message) {
    drop(c, "ended by the ZeroMQ socket half-way through a message (a peer silent past its heartbeat timeout)");
    return false;
  }
  if (from_outside == Io::ended || from_inside == Io::ended) return false;
  if (write_from(c.inside, codec.to_inside) == Io::ended || write_from(c.outside, codec.to_outside) == Io::ended) {
    return false;
  }
  if (codec.refused() && codec.to_outside.empty()) return false;  // its refusal said, the peer is let go
  const bool in_message = codec.mid_message();
  if (in_message && !c.in_message) c.message_since = SteadyClock::now();
  if (!in_message && c.in_message) c.last_message = SteadyClock::now();
  c.in_message = in_message;
  if (in_message && SteadyClock::now() - c.message_since > config_.stall_timeout) {
    drop(c, "a message stalled half-way for more than " + std::to_string(config_.stall_timeout.count()) + " ms");
    return false;
  }
  return true;
}

void ZmtpGate::serve() {
  std::vector<pollfd> fds;
  while (!stop_) {
    fds.assign(1, pollfd{listener_, POLLIN, 0});
    for (const Connection& c : connections_) {
      const GateCodec& codec = *c.codec;
      const short out_events = static_cast<short>((has_room(codec.to_inside) ? POLLIN : 0) |
                                                  (codec.to_outside.empty() && !c.reaching_out ? 0 : POLLOUT));
      const short in_events =
          static_cast<short>((has_room(codec.to_outside) ? POLLIN : 0) | (codec.to_inside.empty() ? 0 : POLLOUT));
      fds.push_back({c.outside, out_events, 0});
      fds.push_back({c.inside, in_events, 0});
    }
    if (::poll(fds.data(), fds.size(), kPollMs) < 0 && errno != EINTR) {
      std::this_thread::sleep_for(std::chrono::milliseconds(kPollMs));  // never ends the thread: the port would die
      continue;
    }
    if (fds[0].revents & POLLIN) admit();
    for (Connection& c : connections_) {
      if (!c.closed && !pump(c)) c.close();
    }
    std::erase_if(connections_, [](const Connection& c) { return c.closed; });
  }
}

}  // namespace swoop
