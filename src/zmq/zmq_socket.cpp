#include "zmq/zmq_socket.h"

#include <zmq.h>

#include <cerrno>
#include <chrono>
#include <cstdint>

#include "core/error.h"

namespace swoop {

namespace {

// One context per process, never destroyed: sockets may outlive static destruction order.
void* context() {
  static void* ctx = zmq_ctx_new();
  return ctx;
}

[[noreturn]] void fail(const std::string& what) {
  throw Error(ErrorCode::socket_error, what + ": " + zmq_strerror(zmq_errno()));
}

int zmq_type(SocketType type) {
  switch (type) {
    case SocketType::req:
      return ZMQ_REQ;
    case SocketType::rep:
      return ZMQ_REP;
    case SocketType::pub:
      return ZMQ_PUB;
    case SocketType::sub:
      return ZMQ_SUB;
    case SocketType::pair:
      return ZMQ_PAIR;
  }
  return ZMQ_REQ;
}

void set_int(void* socket, int option, int value) {
  if (zmq_setsockopt(socket, option, &value, sizeof value) != 0) fail("zmq_setsockopt");
}

}  // namespace

ZmqSocket::ZmqSocket(SocketType type, const SocketOptions& options) : type_(type) {
  socket_ = zmq_socket(context(), zmq_type(type));
  if (!socket_) fail("zmq_socket");
  try {
    configure(options);
  } catch (...) {
    close();  // a constructor that throws runs no destructor
    throw;
  }
}

void ZmqSocket::configure(const SocketOptions& options) {
  set_int(socket_, ZMQ_LINGER, 0);  // a closed socket drops what it still holds: stale by then
  const auto max_bytes = static_cast<std::int64_t>(options.max_message_bytes);
  if (zmq_setsockopt(socket_, ZMQ_MAXMSGSIZE, &max_bytes, sizeof max_bytes) != 0) fail("zmq_setsockopt");
  set_int(socket_, ZMQ_SNDHWM, options.high_water_mark);
  set_int(socket_, ZMQ_RCVHWM, options.high_water_mark);
  set_int(socket_, ZMQ_SNDTIMEO, static_cast<int>(options.send_timeout.count()));
  set_int(socket_, ZMQ_HEARTBEAT_IVL, static_cast<int>(options.heartbeat_interval.count()));
  set_int(socket_, ZMQ_HEARTBEAT_TIMEOUT, static_cast<int>(options.heartbeat_timeout.count()));
  set_int(socket_, ZMQ_HANDSHAKE_IVL, static_cast<int>(options.handshake_timeout.count()));
  if (options.apply_security) options.apply_security(socket_);
  if (type_ == SocketType::sub && zmq_setsockopt(socket_, ZMQ_SUBSCRIBE, "", 0) != 0) fail("zmq_setsockopt");
}

ZmqSocket::~ZmqSocket() { close(); }

ZmqSocket::ZmqSocket(ZmqSocket&& other) noexcept : socket_(other.socket_), type_(other.type_) {
  other.socket_ = nullptr;
}

ZmqSocket& ZmqSocket::operator=(ZmqSocket&& other) noexcept {
  if (this != &other) {
    close();
    socket_ = other.socket_;
    type_ = other.type_;
    other.socket_ = nullptr;
  }
  return *this;
}

void ZmqSocket::close() {
  if (socket_) zmq_close(socket_);
  socket_ = nullptr;
}

void ZmqSocket::bind(const std::string& endpoint) {
  if (zmq_bind(socket_, endpoint.c_str()) != 0) fail("cannot bind " + endpoint);
}

void ZmqSocket::connect(const std::string& endpoint) {
  if (zmq_connect(socket_, endpoint.c_str()) != 0) fail("cannot connect to " + endpoint);
}

void ZmqSocket::allow_new_request_before_reply() {
  set_int(socket_, ZMQ_REQ_CORRELATE, 1);
  set_int(socket_, ZMQ_REQ_RELAXED, 1);
}

void ZmqSocket::publish_events(const std::string& inproc_endpoint, int events) {
  if (zmq_socket_monitor(socket_, inproc_endpoint.c_str(), events) != 0) fail("zmq_socket_monitor");
}

std::string ZmqSocket::last_endpoint() const {
  char buffer[256];
  std::size_t size = sizeof buffer;
  if (zmq_getsockopt(socket_, ZMQ_LAST_ENDPOINT, buffer, &size) != 0) fail("zmq_getsockopt");
  return std::string(buffer);
}

void ZmqSocket::send(const Multipart& parts) {
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const int flags = i + 1 < parts.size() ? ZMQ_SNDMORE : 0;
    while (zmq_send(socket_, parts[i].data(), parts[i].size(), flags) < 0) {
      // A signal (the stop of SIGTERM) interrupts a send blocked on an absent peer before the part is queued: the
      // part is sent again, each try bounded by the send timeout, so the caller sees its stop flag after.
      if (zmq_errno() == EINTR) continue;
      if (zmq_errno() == EAGAIN) throw Error(ErrorCode::peer_timeout, "no peer took the message in time");
      fail("zmq_send");
    }
  }
}

// Polling says a message is there, but a REQ may then drop it: a reply that comes late, on the connection of a
// request it has given up on (after a stall, say), is not an answer to the request it waits on. So the first part
// is taken without waiting, and the poll goes on until the deadline; a blocking read would wait for ever.
namespace {

bool first_part_by(void* socket, zmq_msg_t& part, std::chrono::steady_clock::time_point deadline) {
  while (true) {
    const auto left = std::chrono::duration_cast<Milliseconds>(deadline - std::chrono::steady_clock::now());
    zmq_pollitem_t item{socket, 0, ZMQ_POLLIN, 0};
    const int ready = zmq_poll(&item, 1, static_cast<long>(std::max<long>(0, left.count())));
    if (ready < 0 && zmq_errno() != EINTR) fail("zmq_poll");
    if (ready > 0) {
      if (zmq_msg_recv(&part, socket, ZMQ_DONTWAIT) >= 0) return true;
      if (zmq_errno() != EAGAIN && zmq_errno() != EINTR) fail("zmq_msg_recv");
    }
    if (left.count() <= 0) return false;
  }
}

}  // namespace

std::optional<Multipart> ZmqSocket::receive(Milliseconds timeout) {
  zmq_msg_t part;  // each receive replaces what it held
  zmq_msg_init(&part);
  try {
    if (!first_part_by(socket_, part, std::chrono::steady_clock::now() + timeout)) {
      zmq_msg_close(&part);
      return std::nullopt;
    }
    Multipart parts;
    while (true) {
      parts.emplace_back(static_cast<const char*>(zmq_msg_data(&part)), zmq_msg_size(&part));
      if (!zmq_msg_more(&part)) break;
      while (zmq_msg_recv(&part, socket_, 0) < 0) {
        if (zmq_errno() != EINTR) fail("zmq_msg_recv");  // else: the rest of a message is already here
      }
    }
    zmq_msg_close(&part);
    return parts;
  } catch (...) {
    zmq_msg_close(&part);
    throw;
  }
}

std::string local_endpoint(const std::string& bound) {
  const auto star = bound.find("//*:");
  if (star == std::string::npos) return bound;
  return bound.substr(0, star) + "//127.0.0.1:" + bound.substr(star + 4);
}

}  // namespace swoop
