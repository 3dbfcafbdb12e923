// `swoop_zmtp_flood`: the hostile peer of tests/support/zmtp_flood.h as a command, for
// scripts/bench_memory_attacks.sh.
//   swoop_zmtp_flood flood ENDPOINT MIB        one endless message, 1 MiB parts, up to MIB MiB
//   swoop_zmtp_flood stall ENDPOINT N MIB      N connections, each stalled half-way through a declared MIB MiB part,
//   held 7 s (past the gate's 5 s stall timeout)
// ENDPOINT: tcp://127.0.0.1:PORT or ipc://@NAME.

#include "support/zmtp_flood.h"

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

namespace {

int open_endpoint(const std::string& endpoint) {
  if (endpoint.starts_with("ipc://")) return swoop::test::connect_ipc(endpoint);
  return swoop::test::connect_loopback_tcp(std::stoi(endpoint.substr(endpoint.rfind(':') + 1)));
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 3 && args[0] == "flood") {
    const int fd = open_endpoint(args[1]);
    if (fd < 0) return 2;
    const std::uint64_t sent = swoop::test::flood_one_message(fd, 1u << 20, std::stoull(args[2]) << 20);
    std::printf("flood: %.1f MiB taken before the peer closed (or the limit)\n", static_cast<double>(sent) / (1 << 20));
    return 0;
  }
  if (args.size() == 4 && args[0] == "stall") {
    std::vector<int> fds;
    int held = 0;
    for (int i = 0; i < std::stoi(args[2]); ++i) {
      const int fd = open_endpoint(args[1]);
      if (fd >= 0 && swoop::test::declare_and_stall(fd, std::stoull(args[3]) << 20)) ++held;
      fds.push_back(fd);
    }
    std::printf("stall: %d connection(s) opened and stalled\n", held);
    std::this_thread::sleep_for(std::chrono::seconds(7));
    for (const int fd : fds) ::close(fd);
    return 0;
  }
  std::fprintf(stderr, "usage: swoop_zmtp_flood flood ENDPOINT MIB | stall ENDPOINT N MIB\n");
  return 2;
}
