#pragma once
// ZMTP 3.0 bytes written by hand (RFC 23): what a peer that is not libzmq, or
// does not play by its rules, puts on the wire.

#include <cstdint>
#include <string>
#include <vector>

namespace swoop::test {

using Bytes = std::vector<std::uint8_t>;

inline Bytes zmtp_greeting(const std::string& mechanism = "NULL", std::uint8_t major = 3) {
  Bytes g(64, 0);
  g[0] = 0xFF;
  g[9] = 0x7F;
  g[10] = major;
  for (std::size_t i = 0; i < mechanism.size() && i < 20; ++i) g[12 + i] = static_cast<std::uint8_t>(mechanism[i]);
  return g;
}

// flags: 0x01 more, 0x04 command; the long form is chosen by size.
inline Bytes zmtp_frame(std::uint8_t flags, const std::string& body) {
  Bytes f;
  const std::uint64_t size = body.size();
  if (size > 255) {
    f.push_back(flags | 0x02);
    for (int shift = 56; shift >= 0; shift -= 8) f.push_back(static_cast<std::uint8_t>(size >> shift));
  } else {
    f.push_back(flags);
    f.push_back(static_cast<std::uint8_t>(size));
  }
  f.insert(f.end(), body.begin(), body.end());
  return f;
}

// The NULL mechanism's READY command naming the socket type.
inline Bytes zmtp_ready(const std::string& socket_type) {
  std::string body = "\x05READY\x0bSocket-Type";
  const auto n = static_cast<std::uint32_t>(socket_type.size());
  for (int shift = 24; shift >= 0; shift -= 8) body.push_back(static_cast<char>(n >> shift));
  body += socket_type;
  return zmtp_frame(0x04, body);
}

inline Bytes operator+(Bytes a, const Bytes& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace swoop::test
