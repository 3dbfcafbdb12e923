#pragma once
// A hostile ZMTP peer for the memory tests and scripts/bench_memory_attacks.sh:
// it greets as a REQ (NULL mechanism, or CURVE with an admitted key) and then
// sends one message whose parts never end, or declares a large part and stalls
// in it. Raw sockets: libzmq itself would hold an unfinished message back.

#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>

#include "support/process.h"
#include "support/rfc26_client.h"
#include "support/zmtp_bytes.h"

namespace swoop::test {

inline int connect_loopback_tcp(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  const sockaddr_in address = loopback_address(port);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

// "ipc:///path" or "ipc://@abstract": where a local ZeroMQ socket listens without a gate.
inline int connect_ipc(const std::string& endpoint) {
  std::string path = endpoint.substr(std::strlen("ipc://"));
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::memcpy(address.sun_path, path.data(), std::min(path.size(), sizeof address.sun_path - 1));
  if (path.starts_with("@")) address.sun_path[0] = '\0';
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  const auto size = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + path.size() + (path[0] == '@' ? 0 : 1));
  if (::connect(fd, reinterpret_cast<sockaddr*>(&address), size) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

inline bool send_all(int fd, const Bytes& bytes) {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return false;
    sent += static_cast<std::size_t>(n);
  }
  return true;
}

// Greeting and READY as a REQ, then the server's greeting and READY awaited (libzmq takes data sent before
// its own READY went out for a handshake command, and refuses it), then the REQ's empty delimiter.
inline bool open_as_req(int fd) {
  if (!send_all(fd, zmtp_greeting() + zmtp_ready("REQ"))) return false;
  std::size_t got = 0;
  std::uint8_t reply[256];
  const std::size_t want = 64 + 2;  // its greeting and at least the head of its READY
  for (int tries = 0; got < want && tries < 100; ++tries) {
    pollfd item{fd, POLLIN, 0};
    if (::poll(&item, 1, 20) <= 0) continue;
    const ssize_t n = ::recv(fd, reply, sizeof reply, 0);
    if (n <= 0) return false;
    got += static_cast<std::size_t>(n);
  }
  ::usleep(20000);  // the rest of its READY, and its own handshake done
  return got >= want && send_all(fd, zmtp_frame(0x01, ""));
}

// One message of `part_bytes` parts, all marked MORE, until the peer closes or `limit_bytes` went out.
// Returns the bytes sent.
inline std::uint64_t flood_one_message(int fd, std::size_t part_bytes, std::uint64_t limit_bytes) {
  if (!open_as_req(fd)) return 0;
  const Bytes part = zmtp_frame(0x01, std::string(part_bytes, 'x'));
  std::uint64_t sent = 0;
  while (sent < limit_bytes && send_all(fd, part)) sent += part.size();
  return sent;
}

// Reads `n` bytes within about two seconds; false when the peer closed or kept silent.
inline bool receive_exactly(int fd, std::uint8_t* into, std::size_t n) {
  for (std::size_t got = 0, tries = 0; got < n; ++tries) {
    pollfd item{fd, POLLIN, 0};
    if (tries > 100) return false;
    if (::poll(&item, 1, 20) <= 0) continue;
    const ssize_t r = ::recv(fd, into + got, n - got, 0);
    if (r <= 0) return false;
    got += static_cast<std::size_t>(r);
  }
  return true;
}

// One ZMTP frame as its flags byte and body; nothing when it does not come.
inline std::optional<Bytes> receive_frame(int fd) {
  std::uint8_t head[9];
  if (!receive_exactly(fd, head, 2)) return std::nullopt;
  std::uint64_t size = head[1];
  if (head[0] & 0x02) {
    if (!receive_exactly(fd, head + 2, 7)) return std::nullopt;
    size = 0;
    for (int i = 1; i < 9; ++i) size = (size << 8) | head[i];
  }
  if (size > (1u << 20)) return std::nullopt;
  Bytes frame(1 + size);
  frame[0] = head[0];
  if (!receive_exactly(fd, frame.data() + 1, size)) return std::nullopt;
  return frame;
}

// A CURVE handshake as a REQ holding an admitted key (RFC 26, rfc26_client.h), then one message of
// `part_bytes` parts, all marked MORE, until the peer closes or `limit_bytes` went out. Returns the bytes sent.
inline std::uint64_t flood_one_curve_message(int fd, Rfc26Client& client, std::size_t part_bytes,
                                             std::uint64_t limit_bytes) {
  Bytes greeting(64);
  if (!send_all(fd, client.greeting()) || !receive_exactly(fd, greeting.data(), greeting.size())) return 0;
  if (!send_all(fd, client.hello())) return 0;
  const auto welcome = receive_frame(fd);
  if (!welcome || !client.take_welcome(*welcome)) return 0;
  if (!send_all(fd, client.initiate(socket_type_metadata("REQ")))) return 0;
  const auto ready = receive_frame(fd);
  if (!ready || !client.open_ready(*ready) || !send_all(fd, client.message(0x01, ""))) return 0;
  const std::string part(part_bytes, 'x');
  std::uint64_t sent = 0;
  while (sent < limit_bytes && send_all(fd, client.message(0x01, part))) sent += part.size();
  return sent;
}

// Declares a part of `part_bytes` and sends half of it; the connection is left open, stalled.
inline bool declare_and_stall(int fd, std::size_t part_bytes) {
  Bytes half = zmtp_frame(0x01, std::string(part_bytes, 'x'));
  half.resize(half.size() - part_bytes / 2);
  return open_as_req(fd) && send_all(fd, half);
}

}  // namespace swoop::test
