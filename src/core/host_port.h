#pragma once
// "HOST:PORT", as the frame and bridge links (after "tcp://") and the live view
// take it, read in one place: HOST a name, an IPv4 address or "*" (every
// interface), PORT 0 to 65535, or "*" (0: any free one).

#include <optional>
#include <string>
#include <string_view>

namespace swoop {

struct HostPort {
  std::string host;
  int port = 0;  // 0: any free one
  std::string text() const { return host + ":" + std::to_string(port); }
};

// nullopt when `text` is not HOST:PORT (no colon, an empty host, a port that is not a number in range).
std::optional<HostPort> parse_host_port(std::string_view text);

// 127.x.x.x, ::1 or localhost: a socket bound there is reached from this machine only.
bool is_loopback_host(std::string_view host);

}  // namespace swoop
