// The gate's end of CurveZMQ, driven by a client written here from RFC 26 with libsodium (libzmq's own clients
// are in tests/curve/link_security_test.cpp): the handshake both ways, plaintext to the socket behind it held to
// the plain link's bounds, and each way a hostile peer could try it refused by name: a replayed box, a cookie
// it was not given, a vouch for another server, a HELLO for another key, a key not on the list, unknown flags.

#include "zmq/curve_server_session.h"

#include <gtest/gtest.h>
#include <sodium.h>

#include <cstring>
#include <string>

#include "support/zmtp_bytes.h"

namespace swoop {
namespace {

using test::Bytes;
using test::operator+;

struct KeyPair {
  CurveKey public_key{}, secret_key{};
  KeyPair() { crypto_box_keypair(public_key.data(), secret_key.data()); }
};

Bytes text(const std::string& s) { return {s.begin(), s.end()}; }
Bytes be64(std::uint64_t v) {
  Bytes b(8);
  for (int i = 7; i >= 0; --i, v >>= 8) b[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v);
  return b;
}
Bytes nonce_with(const std::string& prefix, const Bytes& rest) { return text(prefix) + rest; }

Bytes seal(const Bytes& plain, const Bytes& n, const CurveKey& to, const CurveKey& from_secret) {
  Bytes box(plain.size() + crypto_box_MACBYTES);
  EXPECT_EQ(crypto_box_easy(box.data(), plain.data(), plain.size(), n.data(), to.data(), from_secret.data()), 0);
  return box;
}
std::optional<Bytes> open(const Bytes& box, const Bytes& n, const CurveKey& from, const CurveKey& to_secret) {
  Bytes plain(box.size() - crypto_box_MACBYTES);
  if (crypto_box_open_easy(plain.data(), box.data(), box.size(), n.data(), from.data(), to_secret.data()) != 0) {
    return std::nullopt;
  }
  return plain;
}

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

Bytes metadata(const std::string& socket_type) {
  const Bytes ready = test::zmtp_ready(socket_type);
  return Bytes(ready.begin() + 8, ready.end());  // after the frame header and "\x05READY"
}

// A CURVE client of RFC 26, one step at a time, against one session whose socket is a REP.
struct Client {
  KeyPair server, client, transient;
  std::shared_ptr<CurveServerEnd> end = std::make_shared<CurveServerEnd>();
  CurveServerSession session;
  CurveKey server_transient{};
  Bytes cookie;
  std::uint64_t nonce = 0;

  explicit Client(MessageBounds bounds = {4, 1000, 300}, bool allowed = true)
      : end(make_end(server, client, allowed)), session(end, bounds) {}
  static std::shared_ptr<CurveServerEnd> make_end(const KeyPair& s, const KeyPair& c, bool allowed) {
    auto e = std::make_shared<CurveServerEnd>();
    e->public_key = s.public_key;
    e->secret_key = s.secret_key;
    e->admits = [key = c.public_key, allowed](const CurveKey& k) { return allowed && k == key; };
    return e;
  }

  bool send(const Bytes& bytes) { return session.from_outside(bytes); }
  Bytes hello(const CurveKey& sealed_for) {
    const Bytes n = be64(++nonce);
    const Bytes box = seal(Bytes(64, 0), nonce_with("CurveZMQHELLO---", n), sealed_for, transient.secret_key);
    return test::zmtp_frame(0x04, "\x05HELLO\x01" + std::string(1, '\0') + std::string(72, '\0') +
                                      std::string(transient.public_key.begin(), transient.public_key.end()) +
                                      std::string(n.begin(), n.end()) + std::string(box.begin(), box.end()));
  }
  // Up to the WELCOME, read and opened: the server's greeting, then its transient key and cookie.
  void greet_and_hello() {
    ASSERT_TRUE(send(test::zmtp_greeting("CURVE")));
    ASSERT_TRUE(session.from_inside(test::zmtp_greeting("NULL") + test::zmtp_ready("REP")));
    ASSERT_TRUE(send(hello(server.public_key))) << session.violation();
    const auto frames = frames_of(session.to_outside, true);
    ASSERT_EQ(frames.size(), 1u);
    const Bytes& w = frames[0];
    ASSERT_EQ(w.size(), 1u + 168u);
    const Bytes long_nonce(w.begin() + 9, w.begin() + 25);
    const auto plain = open(Bytes(w.begin() + 25, w.end()), nonce_with("WELCOME-", long_nonce), server.public_key,
                            transient.secret_key);
    ASSERT_TRUE(plain) << "WELCOME opens with the server's key";
    std::copy_n(plain->begin(), 32, server_transient.begin());
    cookie.assign(plain->begin() + 32, plain->end());
  }
  Bytes initiate(const CurveKey& vouched_server) {
    const Bytes vn(16, 7);
    const Bytes vouch = seal(Bytes(transient.public_key.begin(), transient.public_key.end()) +
                                 Bytes(vouched_server.begin(), vouched_server.end()),
                             nonce_with("VOUCH---", vn), server_transient, client.secret_key);
    const Bytes plain = Bytes(client.public_key.begin(), client.public_key.end()) + vn + vouch + metadata("REQ");
    const Bytes n = be64(++nonce);
    const Bytes box = seal(plain, nonce_with("CurveZMQINITIATE", n), server_transient, transient.secret_key);
    const Bytes body = text("\x08INITIATE") + cookie + n + box;
    return test::zmtp_frame(0x04, std::string(body.begin(), body.end()));
  }
  // A MESSAGE box around one part; `at` replays a nonce already used.
  Bytes message(std::uint8_t box_flags, const std::string& part, std::optional<std::uint64_t> at = {}) {
    const Bytes n = be64(at ? *at : ++nonce);
    const Bytes box =
        seal(Bytes{box_flags} + text(part), nonce_with("CurveZMQMESSAGEC", n), server_transient, transient.secret_key);
    const Bytes body = text("\x07MESSAGE") + n + box;
    return test::zmtp_frame(0x00, std::string(body.begin(), body.end()));
  }
  void handshake() {
    greet_and_hello();
    ASSERT_TRUE(send(initiate(server.public_key))) << session.violation();
  }
};

TEST(CurveServerSession, TheHandshakeBothWaysThenPlaintextInAndBoxesOut) {
  Client c;
  ASSERT_NO_FATAL_FAILURE(c.handshake());
  const auto ready = frames_of(c.session.to_outside, false);
  ASSERT_EQ(ready.size(), 1u);
  const Bytes& r = ready[0];
  const auto properties =
      open(Bytes(r.begin() + 15, r.end()), nonce_with("CurveZMQREADY---", Bytes(r.begin() + 7, r.begin() + 15)),
           c.server_transient, c.transient.secret_key);
  ASSERT_TRUE(properties);
  EXPECT_EQ(*properties, metadata("REP")) << "the socket's own metadata, sealed";

  const Bytes delimiter = c.message(0x01, "");  // in order: each box's nonce after the last
  ASSERT_TRUE(c.send(delimiter + c.message(0x00, "frame"))) << c.session.violation();
  const Bytes to_socket(c.session.to_inside.front().begin(), c.session.to_inside.front().end());
  Bytes expected = test::zmtp_greeting("NULL") + test::zmtp_ready("REQ") + test::zmtp_frame(0x01, "") +
                   test::zmtp_frame(0x00, "frame");
  EXPECT_EQ(to_socket, expected) << "plain ZMTP, the client's metadata and parts as sent";
  EXPECT_FALSE(c.session.mid_message());

  ASSERT_TRUE(c.session.from_inside(test::zmtp_frame(0x01, "") + test::zmtp_frame(0x04, "\x04PING\x00\x10")));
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
    const auto plain = open(Bytes(b.begin() + 17, b.end()), nonce_with("CurveZMQMESSAGES", n), c.server_transient,
                            c.transient.secret_key);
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
  EXPECT_FALSE(c.send(c.message(0x00, "once", c.nonce)));
  EXPECT_EQ(c.session.violation(), "CURVE MESSAGE nonce not after the last one (a replay)");
  EXPECT_FALSE(c.send(c.message(0x00, "after"))) << "nothing passes after a violation";

  Client flags;
  ASSERT_NO_FATAL_FAILURE(flags.handshake());
  EXPECT_FALSE(flags.send(flags.message(0x80, "odd")));
  EXPECT_EQ(flags.session.violation(), "CURVE MESSAGE with unknown flag bits");
}

TEST(CurveServerSession, AHandshakeThatDoesNotHoldIsRefusedByName) {
  Client other_key;
  ASSERT_TRUE(other_key.send(test::zmtp_greeting("CURVE")));
  EXPECT_FALSE(other_key.send(other_key.hello(KeyPair().public_key)));
  EXPECT_EQ(other_key.session.violation(), "CURVE HELLO not sealed for this server's key");

  Client cookie;
  ASSERT_NO_FATAL_FAILURE(cookie.greet_and_hello());
  cookie.cookie[0] ^= 1;
  EXPECT_FALSE(cookie.send(cookie.initiate(cookie.server.public_key)));
  EXPECT_EQ(cookie.session.violation(), "CURVE INITIATE with a cookie this server did not give");

  Client vouch;
  ASSERT_NO_FATAL_FAILURE(vouch.greet_and_hello());
  EXPECT_FALSE(vouch.send(vouch.initiate(KeyPair().public_key)));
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
  EXPECT_TRUE(c.send(c.initiate(c.server.public_key)));
  EXPECT_TRUE(c.session.refused());
  EXPECT_EQ(frames_of(c.session.to_outside, false), std::vector<Bytes>{Bytes{0x04} + text("\x05"
                                                                                          "ERROR\x03"
                                                                                          "400")});
  EXPECT_TRUE(c.send(c.message(0x00, "ignored")));
  EXPECT_EQ(c.session.to_inside.size(), greeting_only);
}

}  // namespace
}  // namespace swoop
