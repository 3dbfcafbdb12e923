#pragma once
// A TCP proxy on loopback that makes a link behave as a drone's Wi-Fi does: a bandwidth (a token bucket per
// direction), a latency (each chunk held until its time), stalls (no byte moves either way, as when the drone is
// out of reach) and resets (every connection torn down at once, RST, mid-message). One thread, non-blocking
// sockets; what it holds per direction is bounded, so a stalled peer meets TCP's back-pressure as on a real link.

#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <deque>
#include <list>
#include <mutex>
#include <thread>
#include <vector>

#include "support/process.h"

namespace swoop::test {

struct LinkShape {
  double bandwidth_bits_per_s = 0.0;  // 0: as fast as loopback
  std::chrono::milliseconds latency{0};
};

class WifiProxy {
 public:
  using Clock = std::chrono::steady_clock;

  // Listens on a free loopback port, forwarding each connection to `target_port` on loopback.
  explicit WifiProxy(int target_port) : target_port_(target_port) {
    listener_ = ::socket(AF_INET, SOCK_STREAM, 0);
    bind_loopback(listener_, 0);
    sockaddr_in address{};
    socklen_t size = sizeof address;
    ::getsockname(listener_, reinterpret_cast<sockaddr*>(&address), &size);
    port_ = ntohs(address.sin_port);
    ::listen(listener_, 16);
    non_blocking(listener_);
    thread_ = std::thread([this] { run(); });
  }
  ~WifiProxy() {
    stop_ = true;
    thread_.join();
    for (Pair& p : pairs_) close_pair(p, false);
    ::close(listener_);
  }
  WifiProxy(const WifiProxy&) = delete;
  WifiProxy& operator=(const WifiProxy&) = delete;

  int port() const { return port_; }
  void shape(LinkShape s) {
    std::lock_guard lock(mutex_);
    shape_ = s;
  }
  // From now, for `duration`, nothing is read or written on any connection (new ones wait too).
  void stall(std::chrono::milliseconds duration) {
    std::lock_guard lock(mutex_);
    stalled_until_ = Clock::now() + duration;
  }
  // Every connection closed now with a reset, whatever was in flight lost.
  void reset_all() { reset_requested_ = true; }
  std::uint64_t resets() const { return resets_done_; }

 private:
  struct Chunk {
    Clock::time_point due;
    std::vector<char> bytes;
    std::size_t sent = 0;
  };
  struct Direction {
    std::deque<Chunk> queue;
    std::size_t held = 0;  // bytes queued
    double tokens = 0.0;   // bytes it may send now
  };
  struct Pair {
    int a = -1, b = -1;  // the client's end, the target's
    Direction a_to_b, b_to_a;
    bool closed = false;
  };
  static constexpr std::size_t kMostHeld = 1 << 20;  // per direction: then TCP holds the sender back
  static constexpr double kBurstBytes = 16 * 1024;

  static void non_blocking(int fd) { ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK); }

  void accept_new() {
    const int client = ::accept(listener_, nullptr, nullptr);
    if (client < 0) return;
    const int target = ::socket(AF_INET, SOCK_STREAM, 0);
    const sockaddr_in address = loopback_address(target_port_);
    if (::connect(target, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
      ::close(client);  // nobody listens there: the client sees its connection closed, as a refused one
      ::close(target);
      return;
    }
    non_blocking(client);
    non_blocking(target);
    pairs_.push_back({client, target, {}, {}, false});
  }

  static void close_pair(Pair& p, bool reset) {
    if (p.closed) return;
    for (int fd : {p.a, p.b}) {
      if (reset) {
        const linger abort{1, 0};
        ::setsockopt(fd, SOL_SOCKET, SO_LINGER, &abort, sizeof abort);
      }
      ::close(fd);
    }
    p.closed = true;
  }

  // Reads what `from` has into `d`, each chunk due after the latency; false when `from` closed.
  bool read_into(int from, Direction& d, Clock::time_point now, std::chrono::milliseconds latency) {
    while (d.held < kMostHeld) {
      const ssize_t n = ::recv(from, buffer_.data(), buffer_.size(), 0);
      if (n == 0) return false;
      if (n < 0) return errno == EAGAIN || errno == EWOULDBLOCK;
      d.held += static_cast<std::size_t>(n);
      d.queue.push_back({now + latency, std::vector<char>(buffer_.begin(), buffer_.begin() + n), 0});
    }
    return true;
  }

  // Writes what is due and the bucket allows; false when `to` is gone.
  static bool write_from(int to, Direction& d, Clock::time_point now, double bandwidth) {
    while (!d.queue.empty() && d.queue.front().due <= now) {
      Chunk& c = d.queue.front();
      std::size_t n = c.bytes.size() - c.sent;
      if (bandwidth > 0.0) n = std::min(n, static_cast<std::size_t>(d.tokens));
      if (n == 0) return true;
      const ssize_t written = ::send(to, c.bytes.data() + c.sent, n, MSG_NOSIGNAL);
      if (written < 0) return errno == EAGAIN || errno == EWOULDBLOCK;
      c.sent += static_cast<std::size_t>(written);
      d.held -= static_cast<std::size_t>(written);
      if (bandwidth > 0.0) d.tokens -= static_cast<double>(written);
      if (c.sent == c.bytes.size()) d.queue.pop_front();
    }
    return true;
  }

  void run() {
    auto last = Clock::now();
    while (!stop_) {
      const auto now = Clock::now();
      LinkShape shape;
      bool stalled;
      {
        std::lock_guard lock(mutex_);
        shape = shape_;
        stalled = now < stalled_until_;
      }
      if (reset_requested_.exchange(false)) {
        for (Pair& p : pairs_) close_pair(p, true);
        ++resets_done_;
      }
      const double dt = std::chrono::duration<double>(now - last).count();
      last = now;
      if (!stalled) step(now, dt, shape);
      pairs_.remove_if([](const Pair& p) { return p.closed; });
      wait_a_moment();
    }
  }

  void step(Clock::time_point now, double dt, const LinkShape& shape) {
    accept_new();
    const double refill = shape.bandwidth_bits_per_s / 8.0 * dt;
    for (Pair& p : pairs_) {
      for (Direction* d : {&p.a_to_b, &p.b_to_a}) d->tokens = std::min(kBurstBytes, d->tokens + refill);
      const bool open = read_into(p.a, p.a_to_b, now, shape.latency) && read_into(p.b, p.b_to_a, now, shape.latency) &&
                        write_from(p.b, p.a_to_b, now, shape.bandwidth_bits_per_s) &&
                        write_from(p.a, p.b_to_a, now, shape.bandwidth_bits_per_s);
      if (!open) close_pair(p, false);  // one end closed: so does the other, as TCP through a router would
    }
  }

  void wait_a_moment() {
    std::vector<pollfd> fds{{listener_, POLLIN, 0}};
    for (const Pair& p : pairs_) {
      fds.push_back({p.a, POLLIN, 0});
      fds.push_back({p.b, POLLIN, 0});
    }
    ::poll(fds.data(), fds.size(), 1);  // a millisecond: the latency's and the bucket's resolution
  }

  int target_port_;
  int listener_ = -1;
  int port_ = 0;
  std::list<Pair> pairs_;                                    // the proxy thread's
  std::vector<char> buffer_ = std::vector<char>(64 * 1024);  // its reads, before they are queued
  std::mutex mutex_;
  LinkShape shape_;
  Clock::time_point stalled_until_{};
  std::atomic<bool> stop_{false}, reset_requested_{false};
  std::atomic<std::uint64_t> resets_done_{0};
  std::thread thread_;
};

}  // namespace swoop::test
