// The gate's end of CurveZMQ, driven by a client written here from RFC 26 with libsodium (libzmq's own clients
// are in tests/curve/link_security_test.cpp): the handshake both ways, plaintext to the socket behind it held to
// the plain link's bounds, and each way a hostile peer could try it refused by name: a replayed box, a cookie
// it was not given, a vouch for another server, a HELLO for another key, a key not on the list, unknown flags.

#include "zmq/curve_server_session.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "support/rfc26_client.h"

namespace swoop {
namespace {

using test::Bytes;
using test::operator+;

using test::byte_vector;
using test::CurveKeyPair;
using test::Rfc26Client;
using test::socket_type_metadata;

// The ZMTP frames a queue holds, each as its flags byte and body (after its greeting, when it starts with one).
std::vector<Bytes> frames_of(ByteQueue& q, bool starts_with_greeting) {
  CurveServerSession::FrameReader reader;
  std::vector<Bytes> frames;
  const Bytes bytes = (starts_with_greeting ? Bytes{} : Bytes(64, 0)) + Bytes(q.front().begin(), q.front().end());
  reader.feed(
      bytes, [](auto) { return true; },
      [&](std::uint8_t flags, auto body) {
        frames.push_back(Bytes{flags} + Bytes(body.begin(), body.end()));
        return true;
      });
  q.consume(q.size());
  return frames;
}

// One session whose socket is a REP, and a client of it.
struct Client {
  CurveKeyPair server, client;
  CurveServerSession session;
  Rfc26Client peer{server.public_key, client};

  explicit Client(MessageBounds bounds = {4, 1000, 300}, bool allowed = true)
      : session(end_of(server, client, allowed), bounds) {}
  static std::shared_ptr<CurveServerEnd> end_of(const CurveKeyPair& s, const CurveKeyPair& c, bool allowed) {
    auto e = std::make_shared<CurveServerEnd>();
    e->public_key = s.public_key;
    e->secret_key = s.secret_key;
    e->admits = [key = c.public_key, allowed](const CurveKey& k) { return allowed && k == key; };
    return e;
  }

  bool send(const Bytes& bytes) { return session.from_outside(bytes); }
  // Up to the WELCOME, read and opened.
  void greet_and_hello() {
    ASSERT_TRUE(send(peer.greeting()));
    ASSERT_TRUE(session.from_inside(test::zmtp_greeting("NULL") + test::zmtp_ready("REP")));
    ASSERT_TRUE(send(peer.hello())) << session.violation();
    const auto frames = frames_of(session.to_outside, true);
    ASSERT_EQ(frames.size(), 1u);
    ASSERT_TRUE(peer.take_welcome(frames[0])) << "WELCOME opens with the server's key";
  }
  Bytes initiate(std::optional<CurveKey> vouched = std::nullopt) {
    return peer.initiate(socket_type_metadata("REQ"), vouched);
  }
  Bytes message(std::uint8_t flags, const std::string& part, std::optional<std::uint64_t> at = {}) {
    return peer.message(flags, part, at);
  }
  void handshake() {
    greet_and_hello();
    ASSERT_TRUE(send(initiate())) << session.violation();
  }
};

TEST(CurveServerSession, TheHandshakeBothWaysThenPlaintextInAndBoxesOut) {
  Client c;
  ASSERT_NO_FATAL_FAILURE(c.handshake());
  const auto ready = frames_of(c.session.to_outside, false);
  ASSERT_EQ(ready.size(), 1u);
  const auto properties = c.peer.open_ready(ready[0]);
  ASSERT_TRUE(properties);
  EXPECT_EQ(*properties, socket_type_metadata("REP")) << "the socket's own metadata, sealed";

  const Bytes delimiter = c.message(0x01, "");  // in order: each box's nonce after the last
  ASSERT_TRUE(c.send(delimiter + c.message(0x00, "frame"))) << c.session.violation();
  const Bytes to_socket(c.session.to_inside.front().begin(), c.session.to_inside.front().end());
  Bytes expected = test::zmtp_greeting("NULL") + test::zmtp_ready("REQ") + test::zmtp_frame(0x01, "") +
                   test::zmtp_frame(0x00, "frame");
  EXPECT_EQ(to_socket, expected) << "plain ZMTP, the client's metadata and parts as sent";
  EXPECT_FALSE(c.session.mid_message());

  ASSERT_TRUE(c.session.from_inside(test::zmtp_frame(0x01, "") + test::zmtp_frame(0x04, "\x04PING")));
  const auto boxes = frames_of(c.session.to_outside, false);
  ASSERT_EQ(boxes.size(), 2u);
  std::uint64_t last = 1;  // READY's
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Bytes& b = boxes[i];
    EXPECT_EQ(b[0], 0x00) << "a data frame, as libzmq sends MESSAGE";
    const Bytes n(b.begin() + 9, b.begin() + 17);
    std::uint64_t value = 0;
    for (std::uint8_t byte : n) value = (value << 8) | byte;
    EXPECT_GT(value, last);
    last = value;
    const auto plain = c.peer.open_message(b);
    ASSERT_TRUE(plain);
    EXPECT_EQ((*plain)[0], i == 0 ? 0x01 : 0x02) << "MORE, then COMMAND, in the box's flags";
  }
}

TEST(CurveServerSession, AKeyOnTheListCannotSendAMessageBeyondThePlainBounds) {
  Client parts;
  ASSERT_NO_FATAL_FAILURE(parts.handshake());
  Bytes many;
  for (int i = 0; i < 4; ++i) many = many + parts.message(0x01, "p");
  EXPECT_TRUE(parts.send(many));
  EXPECT_TRUE(parts.session.mid_message());
  EXPECT_FALSE(parts.send(parts.message(0x01, "fifth")));
  EXPECT_EQ(parts.session.violation(), "message of more than 4 parts");

  Client bytes;
  ASSERT_NO_FATAL_FAILURE(bytes.handshake());
  EXPECT_TRUE(bytes.send(bytes.message(0x01, std::string(600, 'a'))));
  EXPECT_FALSE(bytes.send(bytes.message(0x00, std::string(600, 'b'))));
  EXPECT_EQ(bytes.session.violation(), "message of more than 1000 bytes");
}

TEST(CurveServerSession, AReplayedBoxAndUnknownFlagsAreRefused) {
  Client c;
  ASSERT_NO_FATAL_FAILURE(c.handshake());
  ASSERT_TRUE(c.send(c.message(0x00, "once")));
  EXPECT_FALSE(c.send(c.message(0x00, "once", c.peer.nonce)));
  EXPECT_EQ(c.session.violation(), "CURVE MESSAGE nonce not after the last one (a replay)");
  EXPECT_FALSE(c.send(c.message(0x00, "after"))) << "nothing passes after a violation";

  Client flags;
  ASSERT_NO_FATAL_FAILURE(flags.handshake());
  EXPECT_FALSE(flags.send(flags.message(0x80, "odd")));
  EXPECT_EQ(flags.session.violation(), "CURVE MESSAGE with unknown flag bits");
}

TEST(CurveServerSession, AHandshakeThatDoesNotHoldIsRefusedByName) {
  Client other_key;
  ASSERT_TRUE(other_key.send(other_key.peer.greeting()));
  EXPECT_FALSE(other_key.send(other_key.peer.hello(CurveKeyPair().public_key)));
  EXPECT_EQ(other_key.session.violation(), "CURVE HELLO not sealed for this server's key");

  Client cookie;
  ASSERT_NO_FATAL_FAILURE(cookie.greet_and_hello());
  cookie.peer.cookie[0] ^= 1;
  EXPECT_FALSE(cookie.send(cookie.initiate()));
  EXPECT_EQ(cookie.session.violation(), "CURVE INITIATE with a cookie this server did not give");

  Client vouch;
  ASSERT_NO_FATAL_FAILURE(vouch.greet_and_hello());
  EXPECT_FALSE(vouch.send(vouch.initiate(CurveKeyPair().public_key)));
  EXPECT_EQ(vouch.session.violation(), "CURVE INITIATE's vouch does not hold");

  Client server_too;
  Bytes greeting = test::zmtp_greeting("CURVE");
  greeting[32] = 1;
  EXPECT_FALSE(server_too.send(greeting));
  EXPECT_EQ(server_too.session.violation(), "CURVE peer says it is a server too");
}

// As libzmq answers a ZAP refusal: ERROR "400", and nothing of the peer reaches the socket.
TEST(CurveServerSession, AKeyNotOnTheListGetsAnErrorAndNothingReachesTheSocket) {
  Client c({4, 1000, 300}, false);
  ASSERT_NO_FATAL_FAILURE(c.greet_and_hello());
  const std::size_t greeting_only = c.session.to_inside.size();
  EXPECT_TRUE(c.send(c.initiate()));
  EXPECT_TRUE(c.session.refused());
  EXPECT_EQ(frames_of(c.session.to_outside, false), std::vector<Bytes>{Bytes{0x04} + byte_vector("\x05"
                                                                                                 "ERROR\x03"
                                                                                                 "400")});
  EXPECT_TRUE(c.send(c.message(0x00, "ignored")));
  EXPECT_EQ(c.session.to_inside.size(), greeting_only);
}

}  // namespace
}  // namespace swoop
