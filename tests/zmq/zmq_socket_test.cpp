// Real ZeroMQ sockets over loopback: bounded waits, signals, lazy-pirate recovery, the gate's connection limit.

#include <gtest/gtest.h>
#include <poll.h>
#include <pthread.h>

#include <atomic>
#include <csignal>
#include <iostream>
#include <thread>

#include "support/test_data.h"
#include "support/zmtp_flood.h"
#include "zmq/lazy_pirate.h"
#include "zmq/zmtp_gate.h"

namespace swoop {
namespace {

using namespace std::chrono_literals;

// A REP socket on a free loopback port and the endpoint a peer connects to.
struct BoundRep {
  ZmqSocket socket{SocketType::rep};
  std::string endpoint;
  BoundRep() {
    socket.bind("tcp://127.0.0.1:*");
    endpoint = socket.last_endpoint();
  }
};

TEST(ZmqSocket, ReceiveReturnsNothingWhenNoMessageArrives) {
  BoundRep rep;
  EXPECT_FALSE(rep.socket.receive(20ms).has_value());
}

TEST(ZmqSocket, MultipartRoundTripOverLoopback) {
  BoundRep rep;
  ZmqSocket req(SocketType::req);
  req.connect(rep.endpoint);
  req.send({"a", std::string("\0b", 2), ""});
  const auto got = rep.socket.receive(2000ms);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(*got, (Multipart{"a", std::string("\0b", 2), ""}));
}

// A bound REQ (the original bridge's) that gave up on a request and sent the next on another connection: the late
// reply to the first arrives, polling says a message is there, and the REQ drops it, not being the answer it waits
// for. The wait must still end at its timeout (it waited for ever, after a Wi-Fi stall, before).
TEST(ZmqSocket, ALateReplyToAnAbandonedRequestDoesNotMakeTheWaitEndless) {
  SocketOptions relaxed;
  relaxed.send_timeout = 500ms;
  ZmqSocket req(SocketType::req, relaxed);
  req.bind("tcp://127.0.0.1:*");
  req.allow_new_request_before_reply();
  ZmqSocket first(SocketType::rep), second(SocketType::rep);
  first.connect(req.last_endpoint());
  second.connect(req.last_endpoint());
  std::this_thread::sleep_for(200ms);  // both connected: requests go round
  req.send({"one"});
  ZmqSocket* got_one = first.receive(1000ms) ? &first : (second.receive(1000ms) ? &second : nullptr);
  ASSERT_NE(got_one, nullptr);
  EXPECT_FALSE(req.receive(50ms).has_value());  // given up on
  req.send({"two"});                            // to the other connection, which never answers
  got_one->send({"late answer to one"});
  std::atomic<bool> returned{false};
  std::thread watchdog([&] {
    for (int i = 0; i < 100 && !returned; ++i) std::this_thread::sleep_for(50ms);
    if (returned) return;
    std::cerr << "receive(300 ms) still waiting after 5 s\n";
    std::_Exit(1);  // the socket cannot be closed under a thread blocked in it
  });
  EXPECT_FALSE(req.receive(300ms).has_value()) << "the late answer is not the answer to two";
  returned = true;
  watchdog.join();
}

TEST(ZmqSocket, PortInUseAndMalformedEndpointAreSocketErrors) {
  BoundRep rep;
  ZmqSocket other(SocketType::rep);
  EXPECT_EQ(test::error_code_of([&] { other.bind(rep.endpoint); }), ErrorCode::socket_error);
  EXPECT_EQ(test::error_code_of([&] { other.connect("not an endpoint"); }), ErrorCode::socket_error);
}

TEST(ZmqSocket, OversizedMessageIsDroppedNotDelivered) {
  SocketOptions small;
  small.max_message_bytes = 100;
  ZmqSocket rep(SocketType::rep, small);
  rep.bind("tcp://127.0.0.1:*");
  ZmqSocket req(SocketType::req);
  req.connect(rep.last_endpoint());
  req.send({std::string(1000, 'x')});
  EXPECT_FALSE(rep.receive(200ms).has_value());
}

// SIGTERM reaching a camera blocked in a send to a server that never completes a handshake: the send goes on to its
// timeout (a named peer_timeout the camera counts), never a socket_error that ends the process with an error.
TEST(ZmqSocket, ASignalDuringABlockedSendIsNotAnError) {
  struct sigaction interrupt {};
  interrupt.sa_handler = [](int) {};  // no SA_RESTART: the blocked call returns EINTR
  struct sigaction before {};
  ASSERT_EQ(sigaction(SIGUSR1, &interrupt, &before), 0);
  SocketOptions options;
  options.send_timeout = 600ms;
  ZmqSocket req(SocketType::req, options);
  req.bind("tcp://127.0.0.1:*");  // a bound REQ without a peer blocks in send
  const pthread_t sender = pthread_self();
  std::thread signaller([sender] {
    std::this_thread::sleep_for(100ms);
    pthread_kill(sender, SIGUSR1);
  });
  const auto code = test::error_code_of([&] { req.send({"to nobody"}); });
  signaller.join();
  sigaction(SIGUSR1, &before, nullptr);
  EXPECT_EQ(code, ErrorCode::peer_timeout);
}

TEST(ZmqSocket, LocalEndpointOfAWildcardBind) {
  EXPECT_EQ(local_endpoint("tcp://*:2222"), "tcp://127.0.0.1:2222");
  EXPECT_EQ(local_endpoint("tcp://10.0.0.2:5555"), "tcp://10.0.0.2:5555");
}

TEST(LazyPirate, SilentPeerTimesOutThenTheReopenedSocketReachesAPeerThatAnswers) {
  BoundRep rep;
  LazyPirateClient client({rep.endpoint, EndpointRole::connect}, 100ms);
  EXPECT_FALSE(client.request({"first"}).has_value());  // the peer takes it but never answers
  EXPECT_EQ(client.reopen_count(), 1);
  ASSERT_TRUE(rep.socket.receive(1000ms).has_value());
  rep.socket.send({"late reply to a closed socket"});

  std::thread answer([&] {
    const auto request = rep.socket.receive(2000ms);
    if (request) rep.socket.send({"re: " + request->front()});
  });
  const auto reply = client.request({"second"});
  answer.join();
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->front(), "re: second");  // never the stale reply to "first"
}

TEST(LazyPirate, BoundRequesterKeepsItsPortAndDropsTheLateReply) {
  LazyPirateClient client({"tcp://127.0.0.1:*", EndpointRole::bind}, 400ms);
  const std::string endpoint = client.endpoint();
  EXPECT_FALSE(client.request({"nobody"}).has_value());
  EXPECT_EQ(client.endpoint(), endpoint);

  ZmqSocket rep(SocketType::rep);
  rep.connect(endpoint);
  std::thread slow_then_prompt([&] {
    const auto first = rep.receive(2000ms);
    if (!first) return;
    std::this_thread::sleep_for(600ms);  // past the client's deadline, well within the next request's
    rep.send({"re: " + first->front()});
    const auto second = rep.receive(2000ms);
    if (second) rep.send({"re: " + second->front()});
  });
  EXPECT_FALSE(client.request({"first"}).has_value());
  const auto reply = client.request({"second"});
  slow_then_prompt.join();
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->front(), "re: second");
}

// Four idle ZeroMQ peers (they answer heartbeats, so nothing else would end them) hold every connection the gate
// allows; a camera that connects next is still served: the idlest makes room for it.
TEST(ZmtpGate, IdlePeersAtTheConnectionLimitMakeRoomForANewOne) {
  GuardedListener rep(SocketType::rep, "tcp://127.0.0.1:*", GateConfig{});
  std::vector<LazyPirateClient> idle;
  for (int i = 0; i < GateConfig{}.max_connections; ++i) {
    idle.emplace_back(PeerEndpoint{rep.endpoint(), EndpointRole::connect}, 1000ms);
  }
  std::this_thread::sleep_for(1500ms);  // connected, handshaken, idle past the eviction limit
  LazyPirateClient camera({rep.endpoint(), EndpointRole::connect}, 2000ms);
  std::optional<Multipart> reply;
  std::thread sender([&] { reply = camera.request({"frame"}); });
  const auto request = rep.socket().receive(3000ms);
  if (request) rep.socket().send({"OK"});
  sender.join();
  ASSERT_TRUE(reply.has_value());
  const auto drops = rep.take_drops();
  ASSERT_FALSE(drops.empty());
  EXPECT_NE(drops.front().find("closed to admit a new connection"), std::string::npos) << drops.front();
}

// A flood of peers that break the protocol (garbage handshakes, say) is said in ten lines, then a line a second
// that counts the drops it did not say: a log cannot be flooded through the gate.
TEST(ZmtpGate, AFloodOfBadPeersIsSaidInAFewLinesAndTheRestCounted) {
  GateConfig gate;
  gate.max_connections = 64;
  gate.connections_per_s = gate.connection_burst = 1000.0;
  GuardedListener rep(SocketType::rep, "tcp://127.0.0.1:*", gate);
  const int port = std::stoi(rep.endpoint().substr(rep.endpoint().rfind(':') + 1));
  const auto bad_peer = [&] {
    const int fd = test::connect_loopback_tcp(port);
    test::send_all(fd, test::Bytes{'G', 'E', 'T', ' ', '/'});
    return fd;
  };
  const auto closed_by_the_gate = [](int fd) {  // after what libzmq's greeting got out first, an end or a reset
    char bytes[64];
    for (pollfd item{fd, POLLIN, 0}; ::poll(&item, 1, 5000) > 0;) {
      if (::recv(fd, bytes, sizeof bytes, 0) <= 0) return true;
    }
    return false;
  };
  std::vector<int> fds;
  for (int i = 0; i < 30; ++i) fds.push_back(bad_peer());
  for (int fd : fds) ASSERT_TRUE(closed_by_the_gate(fd));
  std::vector<std::string> said = rep.take_drops();
  std::this_thread::sleep_for(1200ms);
  for (auto& line : rep.take_drops()) said.push_back(line);
  EXPECT_EQ(said.size(), 10u) << "the burst, then nothing more until a line's worth of time passed";
  fds.push_back(bad_peer());
  ASSERT_TRUE(test::eventually(
      [&] {
        for (auto& line : rep.take_drops()) said.push_back(line);
        return said.size() > 10;
      },
      5.0));
  EXPECT_NE(said.back().find("(and 20 more since, unsaid)"), std::string::npos) << said.back();
  for (int fd : fds) ::close(fd);
}

// A source that opens connections faster than the gate's rate gets them closed at accept, before any handshake
// (a flood of CURVE HELLOs cost the server a core); said once, with the count; its bucket refills.
TEST(ZmtpGate, ConnectionsBeyondASourcesRateAreClosedAtAcceptAndSaidOnce) {
  GateConfig gate;
  gate.max_connections = 64;
  gate.connections_per_s = 5.0;
  gate.connection_burst = 10.0;
  GuardedListener rep(SocketType::rep, "tcp://127.0.0.1:*", gate);
  const int port = std::stoi(rep.endpoint().substr(rep.endpoint().rfind(':') + 1));
  // Whether the connection is served: libzmq's greeting comes through the gate, or the gate closes it.
  const auto served = [&](int fd) {
    pollfd item{fd, POLLIN, 0};
    char byte = 0;
    return ::poll(&item, 1, 1000) > 0 && ::recv(fd, &byte, 1, 0) == 1;
  };
  std::vector<int> fds;
  for (int i = 0; i < 30; ++i) fds.push_back(test::connect_loopback_tcp(port));
  int admitted = 0;
  for (int fd : fds) admitted += served(fd);
  EXPECT_GE(admitted, 10);
  EXPECT_LE(admitted, 14) << "10 at once, and 5 a second";
  const auto said = rep.take_drops();
  ASSERT_EQ(said.size(), 1u);
  EXPECT_NE(said[0].find("127.0.0.1 beyond 5 a second refused at accept"), std::string::npos) << said[0];
  for (int fd : fds) ::close(fd);
  std::this_thread::sleep_for(1s);
  const int later = test::connect_loopback_tcp(port);
  EXPECT_TRUE(served(later)) << "the bucket refilled";
  ::close(later);
}

}  // namespace
}  // namespace swoop
