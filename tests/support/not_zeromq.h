#pragma once
// Something that is not ZeroMQ listening on a loopback port (a web server the
// bridge's port was lent to while the bridge was down): every connection it
// accepts gets one HTTP answer and is kept open, as HTTP/1.1 keeps it, until
// the listener goes.

#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "support/process.h"

namespace swoop::test {

class NotZeroMqListener {
 public:
  explicit NotZeroMqListener(int port) : fd_(::socket(AF_INET, SOCK_STREAM, 0)) {
    bound_ = bind_loopback(fd_, port) && ::listen(fd_, 16) == 0;
    thread_ = std::thread([this] { serve(); });
  }
  ~NotZeroMqListener() {
    stop_ = true;
    thread_.join();
    for (const int client : clients_) ::close(client);
    ::close(fd_);
  }
  NotZeroMqListener(const NotZeroMqListener&) = delete;
  NotZeroMqListener& operator=(const NotZeroMqListener&) = delete;

  bool bound() const { return bound_; }
  int connections() const { return connections_; }

 private:
  void serve() {
    const std::string answer = "HTTP/1.1 400 Bad Request\r\nContent-Length: 0\r\n\r\n";
    while (!stop_) {
      pollfd item{fd_, POLLIN, 0};
      if (::poll(&item, 1, 20) <= 0) continue;
      const int client = ::accept(fd_, nullptr, nullptr);
      if (client < 0) continue;
      ++connections_;
      [[maybe_unused]] const auto sent = ::send(client, answer.data(), answer.size(), MSG_NOSIGNAL);
      clients_.push_back(client);
    }
  }

  int fd_;
  bool bound_ = false;
  std::atomic<bool> stop_{false};
  std::atomic<int> connections_{0};
  std::vector<int> clients_;  // the serving thread's
  std::thread thread_;
};

}  // namespace swoop::test
