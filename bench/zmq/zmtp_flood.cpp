// `swoop_zmtp_flood`: the hostile peer of tests/support/zmtp_flood.h as a command, for
// scripts/bench_memory_attacks.sh.
//   swoop_zmtp_flood flood ENDPOINT MIB        one endless message, 1 MiB parts, up to MIB MiB
//   swoop_zmtp_flood stall ENDPOINT N MIB      N connections, each stalled half-way through a declared MIB MiB part,
//   held 7 s (past the gate's 5 s stall timeout)
//   swoop_zmtp_flood hello ENDPOINT SECONDS THREADS  CURVE handshakes with random keys, one connection each, as
//   fast as THREADS threads can open them, for SECONDS: the server must open each HELLO's box to refuse it
//   swoop_zmtp_flood stolen ENDPOINT MIB CLIENT.key_secret SERVER.key  flood's endless message under CURVE, from a
//   peer holding an admitted client's key
// ENDPOINT: tcp://127.0.0.1:PORT or ipc://@NAME.

#include "support/zmtp_flood.h"

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "curve/curve_certificate.h"

namespace {

int open_endpoint(const std::string& endpoint) {
  if (endpoint.starts_with("ipc://")) return swoop::test::connect_ipc(endpoint);
  return swoop::test::connect_loopback_tcp(std::stoi(endpoint.substr(endpoint.rfind(':') + 1)));
}

// A ZMTP 3.0 greeting for CURVE (client) and a HELLO of random keys and box (RFC 26: 200 bytes).
std::vector<std::uint8_t> random_hello(std::mt19937& random) {
  std::vector<std::uint8_t> out{0xFF, 0, 0, 0, 0, 0, 0, 0, 1, 0x7F, 3, 0};
  const std::string mechanism = "CURVE";
  out.insert(out.end(), mechanism.begin(), mechanism.end());
  out.resize(64, 0);                   // mechanism padding, as-server 0, filler
  out.insert(out.end(), {0x04, 200});  // a short command frame
  const std::string name = "\x05HELLO";
  out.insert(out.end(), name.begin(), name.end());
  out.insert(out.end(), {1, 0});
  out.resize(out.size() + 72, 0);  // anti-amplification padding
  for (int i = 0; i < 32 + 8 + 80; ++i) out.push_back(static_cast<std::uint8_t>(random()));
  return out;
}

int hello_flood(const std::string& endpoint, double seconds, int threads) {
  std::atomic<std::uint64_t> sent{0}, answered{0};
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      std::mt19937 random(static_cast<std::uint32_t>(t + 1));
      while (std::chrono::steady_clock::now() < until) {
        const int fd = open_endpoint(endpoint);
        if (fd < 0) continue;
        const auto hello = random_hello(random);
        if (::send(fd, hello.data(), hello.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(hello.size())) ++sent;
        std::uint8_t buffer[256];
        pollfd item{fd, POLLIN, 0};
        // The server greeting back counts; the gate closing at accept does not.
        if (::poll(&item, 1, 200) > 0 && ::recv(fd, buffer, sizeof buffer, 0) > 0) ++answered;
        ::close(fd);
      }
    });
  }
  for (auto& t : pool) t.join();
  std::printf("hello: %llu handshakes sent, %llu greeted back\n", static_cast<unsigned long long>(sent.load()),
              static_cast<unsigned long long>(answered.load()));
  return 0;
}

swoop::CurveKey key_of(const std::string& z85) {
  const auto bytes = swoop::curve_key_bytes(z85);
  swoop::CurveKey key{};
  if (bytes) std::copy(bytes->begin(), bytes->end(), key.begin());
  return key;
}

int stolen_key_flood(const std::string& endpoint, std::uint64_t mib, const std::string& client_certificate,
                     const std::string& server_certificate) {
  const swoop::CurveKeys client = swoop::read_curve_certificate(client_certificate);
  swoop::test::Rfc26Client peer(key_of(swoop::read_curve_certificate(server_certificate).public_key),
                                {key_of(client.public_key), key_of(client.secret_key)});
  const int fd = open_endpoint(endpoint);
  if (fd < 0) return 2;
  const std::uint64_t sent = swoop::test::flood_one_curve_message(fd, peer, 1u << 20, mib << 20);
  std::printf("stolen: %.1f MiB taken under CURVE before the peer closed (or the limit)\n",
              static_cast<double>(sent) / (1 << 20));
  ::close(fd);
  return 0;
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
  if (args.size() == 4 && args[0] == "hello") return hello_flood(args[1], std::stod(args[2]), std::stoi(args[3]));
  if (args.size() == 5 && args[0] == "stolen") return stolen_key_flood(args[1], std::stoull(args[2]), args[3], args[4]);
  std::fprintf(stderr,
               "usage: swoop_zmtp_flood flood ENDPOINT MIB | stall ENDPOINT N MIB | hello ENDPOINT S N | "
               "stolen ENDPOINT MIB CLIENT.key_secret SERVER.key\n");
  return 2;
}
