// CurveZMQ on swoop's sockets: an admitted client is served through the gate, and each way in for anyone
// else (a key not on the list, a plain-text peer, a client that trusts another server key) is shut and said;
// the gate reads CURVE's framing and still bounds what an admitted client may send.

#include "curve/link_security.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "support/test_data.h"
#include "support/zmtp_bytes.h"
#include "support/zmtp_flood.h"
#include "zmq/lazy_pirate.h"
#include "zmq/persistent_connection.h"
#include "zmq/zmtp_gate.h"

namespace swoop {
namespace {

using namespace std::chrono_literals;
using test::Bytes;
using test::zmtp_frame;
using test::zmtp_greeting;
using test::operator+;
namespace fs = std::filesystem;

const MessageBounds kBounds{3, 1000, 300};

std::size_t passed_curve(const Bytes& stream) {
  ZmtpInspector inspector(kBounds, ZmtpMechanism::curve);
  return inspector.accept(stream);
}

const Bytes kCurveHandshake = zmtp_greeting("CURVE") + zmtp_frame(0x04, "\x05HELLO" + std::string(194, 'h')) +
                              zmtp_frame(0x04, "\x08INITIATE" + std::string(250, 'i'));

TEST(ZmtpInspectorCurve, HandshakeCommandsThenBoxesUpToTheMessageBound) {
  const Bytes boxes = zmtp_frame(0x00, std::string(1000 + kCurveMessageOverhead, 'm')) + zmtp_frame(0x04, "boxed");
  EXPECT_EQ(passed_curve(kCurveHandshake + boxes), kCurveHandshake.size() + boxes.size());

  const Bytes over = zmtp_frame(0x00, std::string(1001 + kCurveMessageOverhead, 'm'));
  ZmtpInspector inspector(kBounds, ZmtpMechanism::curve);
  EXPECT_EQ(inspector.accept(kCurveHandshake + over), kCurveHandshake.size() + 8);
  EXPECT_EQ(inspector.violation(), "CURVE message box of 1034 bytes (at most 1033)");
}

TEST(ZmtpInspectorCurve, WhatBreaksCurvesFramingIsStopped) {
  EXPECT_EQ(passed_curve(zmtp_greeting("NULL")), 12u);  // a plain-text peer at a CURVE socket
  const Bytes greeting = zmtp_greeting("CURVE");
  EXPECT_EQ(passed_curve(greeting + zmtp_frame(0x00, "data first")), greeting.size() + 1);
  const Bytes big_hello = zmtp_frame(0x04, "\x05HELLO" + std::string(400, 'h'));
  EXPECT_EQ(passed_curve(greeting + big_hello), greeting.size() + 8);
  EXPECT_EQ(passed_curve(kCurveHandshake + zmtp_frame(0x01, "more")), kCurveHandshake.size() + 1);
  ZmtpInspector plain(kBounds);
  EXPECT_EQ(plain.accept(zmtp_greeting("CURVE")), 12u);
  EXPECT_EQ(plain.violation(), "ZMTP mechanism is not NULL");
}

// A vision-side REP, CURVE server behind a gate, its allow-list made of the certificates in a folder.
struct CurveRep {
  fs::path dir;
  CurveServer server;
  GuardedListener listener;
  CurveRep(const fs::path& keys_dir, const GateConfig& gate = {})
      : dir(keys_dir),
        server(curve_server_from_files((dir / "vision.key_secret").string(), (dir / "clients").string())),
        listener(SocketType::rep, "tcp://127.0.0.1:*", gate, options()) {}
  SocketOptions options() const { return secured({}, server); }
  // Serves one request within `wait`; true when one came.
  bool serve_one(Milliseconds wait) {
    const auto request = listener.socket().receive(wait);
    if (request) listener.socket().send({"OK"});
    return request.has_value();
  }
};

fs::path keys_for(const std::string& name) {
  const fs::path dir = test::temp_dir(name);
  fs::create_directories(dir / "clients");
  write_curve_certificates(dir.string(), "vision", generate_curve_keys());
  write_curve_certificates((dir / "clients").string(), "camera", generate_curve_keys());
  write_curve_certificates((dir / "clients").string(), "bridge", generate_curve_keys());
  fs::rename(dir / "clients" / "camera.key_secret", dir / "camera.key_secret");  // secrets stay with their owner
  fs::rename(dir / "clients" / "bridge.key_secret", dir / "bridge.key_secret");
  write_curve_certificates(dir.string(), "stranger", generate_curve_keys());
  return dir;
}

// One request from a REQ with this security; true when it was answered.
bool answered(CurveRep& rep, const LinkSecurity& security, const Multipart& request = {"frame"}) {
  LazyPirateClient client({rep.listener.endpoint(), EndpointRole::connect}, 1500ms, secured({}, security));
  std::optional<Multipart> reply;
  std::thread sender([&] { reply = client.request(request); });
  rep.serve_one(2000ms);
  sender.join();
  return reply.has_value();
}

TEST(LinkSecurity, AnAdmittedClientIsServedThroughTheGateAndEveryoneElseIsKeptOut) {
  const fs::path dir = keys_for("curve_links");
  CurveRep rep(dir);
  EXPECT_EQ(describe(LinkSecurity{rep.server}), "CURVE server (2 allowed clients)");
  const std::string vision_key = (dir / "vision.key").string();
  const CurveClient camera = curve_client_from_files((dir / "camera.key_secret").string(), vision_key);
  EXPECT_TRUE(answered(rep, camera));
  EXPECT_TRUE(answered(rep, curve_client_from_files((dir / "bridge.key_secret").string(), vision_key)));
  EXPECT_TRUE(rep.server.clients->take_refusals().empty());

  const CurveClient stranger = curve_client_from_files((dir / "stranger.key_secret").string(), vision_key);
  EXPECT_FALSE(answered(rep, stranger));
  const auto refusals = rep.server.clients->take_refusals();
  ASSERT_FALSE(refusals.empty());
  EXPECT_EQ(refusals.front(), "CURVE client " + stranger.keys.public_key + " refused: not among the 2 allowed keys");

  EXPECT_FALSE(answered(rep, PlainText{}));
  const auto drops = rep.listener.take_drops();
  ASSERT_FALSE(drops.empty());
  EXPECT_NE(drops.front().find("ZMTP mechanism is not CURVE"), std::string::npos) << drops.front();

  CurveClient fooled = camera;  // trusts a server key the vision side does not hold: never talks to it
  fooled.server_public_key = generate_curve_keys().public_key;
  EXPECT_FALSE(answered(rep, fooled));
  EXPECT_TRUE(answered(rep, camera));  // and the server goes on serving
}

TEST(LinkSecurity, TheGateBoundsWhatAnAdmittedClientSends) {
  const fs::path dir = keys_for("curve_bounds");
  GateConfig gate;
  gate.bounds = MessageBounds{4, 64u << 10, 4096};
  CurveRep rep(dir, gate);
  const CurveClient camera =
      curve_client_from_files((dir / "camera.key_secret").string(), (dir / "vision.key").string());
  EXPECT_TRUE(answered(rep, camera, {std::string(60u << 10, 'f')}));
  EXPECT_FALSE(answered(rep, camera, {std::string(65u << 10, 'f')}));
  // The gate ends CURVE, so a whole message is bounded as on a plain link: a key's holder (stolen from the drone,
  // say) cannot send one without end. With the REQ's empty delimiter: five parts, then 80 KiB in one message.
  EXPECT_FALSE(answered(rep, camera, {"a", "b", "c", "d"}));
  EXPECT_FALSE(answered(rep, camera, {std::string(40u << 10, 'f'), std::string(40u << 10, 'g')}));
  EXPECT_TRUE(answered(rep, camera, {std::string(60u << 10, 'f')})) << "and it goes on serving";
  const auto drops = rep.listener.take_drops();
  ASSERT_EQ(drops.size(), 3u) << testing::PrintToString(drops);
  EXPECT_NE(drops[0].find("CURVE message box of"), std::string::npos) << drops[0];
  EXPECT_NE(drops[1].find("message of more than 4 parts"), std::string::npos) << drops[1];
  EXPECT_NE(drops[2].find("message of more than 65536 bytes"), std::string::npos) << drops[2];
}

CurveKey key_of(const std::string& z85) {
  const auto bytes = curve_key_bytes(z85);
  CurveKey key{};
  if (bytes) std::copy(bytes->begin(), bytes->end(), key.begin());
  return key;
}

// A peer holding an admitted key (stolen from the drone, say) that sends one message of 1 MiB parts without end:
// through the gate it is cut off at the message bound, said, and the server goes on serving (libzmq alone, which
// ends CURVE without the gate, holds every part: 256 MiB in scripts/bench_memory_attacks.sh).
TEST(LinkSecurity, AnAdmittedKeysEndlessMessageIsCutOffAtTheBound) {
  const fs::path dir = keys_for("curve_stolen");
  GateConfig gate;
  gate.bounds = MessageBounds{100, 4u << 20, 4096};
  CurveRep rep(dir, gate);
  const CurveKeys camera = read_curve_certificate((dir / "camera.key_secret").string());
  test::Rfc26Client thief(key_of(read_curve_certificate((dir / "vision.key").string()).public_key),
                          {key_of(camera.public_key), key_of(camera.secret_key)});
  const std::string endpoint = rep.listener.endpoint();
  const int fd = test::connect_loopback_tcp(std::stoi(endpoint.substr(endpoint.rfind(':') + 1)));
  ASSERT_GE(fd, 0);
  const std::uint64_t sent = test::flood_one_curve_message(fd, thief, 1u << 20, 256u << 20);
  ::close(fd);
  EXPECT_GT(sent, 2u << 20) << "the handshake held: parts went in";
  EXPECT_LT(sent, 16u << 20) << "cut off near the 4 MiB bound (what the sockets' buffers hold aside)";
  const auto drops = rep.listener.take_drops();
  ASSERT_EQ(drops.size(), 1u) << testing::PrintToString(drops);
  EXPECT_NE(drops[0].find("message of more than 4194304 bytes"), std::string::npos) << drops[0];
  EXPECT_TRUE(
      answered(rep, curve_client_from_files((dir / "camera.key_secret").string(), (dir / "vision.key").string())));
}

// The same on the gate of a socket that connects out (vision's REP to the bridge's bound REQ): the far end, holding
// an admitted key, is cut off at the bound.
TEST(LinkSecurity, AConnectingSocketsGateEndsCurveToo) {
  const fs::path dir = keys_for("curve_stolen_connect");
  const int listener = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address = test::loopback_address(0);
  socklen_t size = sizeof address;
  ASSERT_EQ(::bind(listener, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);
  ASSERT_EQ(::listen(listener, 4), 0);
  ::getsockname(listener, reinterpret_cast<sockaddr*>(&address), &size);
  const CurveServer server = curve_server_from_files((dir / "vision.key_secret").string(), (dir / "clients").string());
  PersistentConnection rep(SocketType::rep, "tcp://127.0.0.1:" + std::to_string(ntohs(address.sin_port)),
                           secured({}, server), GateConfig{MessageBounds{100, 4u << 20, 4096}});
  pollfd item{listener, POLLIN, 0};
  ASSERT_GT(::poll(&item, 1, 5000), 0) << "the gate connects out";
  const int fd = ::accept(listener, nullptr, nullptr);
  const CurveKeys bridge = read_curve_certificate((dir / "bridge.key_secret").string());
  test::Rfc26Client thief(key_of(read_curve_certificate((dir / "vision.key").string()).public_key),
                          {key_of(bridge.public_key), key_of(bridge.secret_key)});
  const std::uint64_t sent = test::flood_one_curve_message(fd, thief, 1u << 20, 256u << 20);
  ::close(fd);
  ::close(listener);
  EXPECT_GT(sent, 2u << 20) << "the handshake held: parts went in";
  EXPECT_LT(sent, 16u << 20);
  std::vector<std::string> said;
  ASSERT_TRUE(test::eventually(
      [&] {
        rep.receive(Milliseconds(10));
        for (auto& line : rep.take_reopens()) said.push_back(line);
        return std::any_of(said.begin(), said.end(),
                           [](const std::string& l) { return l.find("message of more than 4194304 bytes") != l.npos; });
      },
      5.0))
      << testing::PrintToString(said);
}

TEST(LinkSecurity, KeysThatCannotServeAreNamedErrors) {
  const fs::path dir = keys_for("curve_config");
  const std::string clients = (dir / "clients").string();
  EXPECT_EQ(test::error_code_of([&] { curve_server_from_files((dir / "vision.key").string(), clients); }),
            ErrorCode::invalid_config);  // a public certificate proves nothing
  EXPECT_EQ(test::error_code_of(
                [&] { curve_server_from_files((dir / "vision.key_secret").string(), (dir / "none").string()); }),
            ErrorCode::file_not_found);
  fs::create_directories(dir / "empty");
  std::ofstream(dir / "empty" / "README") << "no certificates here";
  EXPECT_EQ(test::error_code_of(
                [&] { curve_server_from_files((dir / "vision.key_secret").string(), (dir / "empty").string()); }),
            ErrorCode::invalid_config);
  const SocketOptions unlisted = secured({}, CurveServer{generate_curve_keys(), nullptr});
  EXPECT_EQ(test::error_code_of([&] { ZmqSocket socket(SocketType::rep, unlisted); }), ErrorCode::socket_error);
}

}  // namespace
}  // namespace swoop
