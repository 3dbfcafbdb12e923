#pragma once
// A CurveZMQ client written from RFC 26 with libsodium, as bytes: what a peer holding a client's key (stolen from
// the drone, say) can put on the wire, including what libzmq never would (a replayed box, a message without
// end). For the gate's tests and the attack tool (bench/zmq/zmtp_flood.cpp); libzmq's own client is tested apart.

#include <sodium.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "support/zmtp_bytes.h"
#include "zmq/curve_server_session.h"

namespace swoop::test {

struct CurveKeyPair {
  CurveKey public_key{}, secret_key{};
  CurveKeyPair() {
    if (sodium_init() >= 0) crypto_box_keypair(public_key.data(), secret_key.data());
  }
  CurveKeyPair(const CurveKey& p, const CurveKey& s) : public_key(p), secret_key(s) {}
};

inline Bytes be64(std::uint64_t v) {
  Bytes b(8);
  for (int i = 7; i >= 0; --i, v >>= 8) b[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v);
  return b;
}
inline Bytes byte_vector(std::string_view s) { return {s.begin(), s.end()}; }
inline Bytes byte_vector(const CurveKey& k) { return {k.begin(), k.end()}; }
inline Bytes nonce_with(std::string_view prefix, const Bytes& rest) { return byte_vector(prefix) + rest; }

inline Bytes seal(const Bytes& plain, const Bytes& nonce, const CurveKey& to, const CurveKey& from_secret) {
  Bytes box(plain.size() + crypto_box_MACBYTES);
  if (crypto_box_easy(box.data(), plain.data(), plain.size(), nonce.data(), to.data(), from_secret.data()) != 0) {
    box.clear();
  }
  return box;
}
inline std::optional<Bytes> open_box(std::span<const std::uint8_t> box, const Bytes& nonce, const CurveKey& from,
                                     const CurveKey& to_secret) {
  if (box.size() < crypto_box_MACBYTES) return std::nullopt;
  Bytes plain(box.size() - crypto_box_MACBYTES);
  if (crypto_box_open_easy(plain.data(), box.data(), box.size(), nonce.data(), from.data(), to_secret.data()) != 0) {
    return std::nullopt;
  }
  return plain;
}

// The properties of a NULL READY naming a socket type, as metadata.
inline Bytes socket_type_metadata(const std::string& socket_type) {
  const Bytes ready = zmtp_ready(socket_type);
  return Bytes(ready.begin() + 8, ready.end());  // after the frame header and "\x05READY"
}

// Frames are given and taken as their flags byte then body.
class Rfc26Client {
 public:
  Rfc26Client(const CurveKey& server_public, const CurveKeyPair& client) : server_(server_public), client_(client) {}

  Bytes greeting() const { return zmtp_greeting("CURVE"); }
  Bytes hello(std::optional<CurveKey> sealed_for = std::nullopt) {
    const Bytes n = be64(++nonce);
    const Bytes box =
        seal(Bytes(64, 0), nonce_with("CurveZMQHELLO---", n), sealed_for.value_or(server_), transient_.secret_key);
    Bytes body(200, 0);  // name, version 1.0, 72 bytes of anti-amplification padding, C', nonce, box
    const std::string_view name = "\x05HELLO";
    std::copy(name.begin(), name.end(), body.begin());
    body[6] = 1;
    std::copy(transient_.public_key.begin(), transient_.public_key.end(), body.begin() + 80);
    std::copy(n.begin(), n.end(), body.begin() + 112);
    std::copy(box.begin(), box.end(), body.begin() + 120);
    return command(body);
  }
  // WELCOME: the server's transient key and its cookie, opened with the server's key.
  bool take_welcome(const Bytes& frame) {
    if (frame.size() != 1 + 168) return false;
    const Bytes long_nonce(frame.begin() + 9, frame.begin() + 25);
    const auto plain =
        open_box(std::span(frame).subspan(25), nonce_with("WELCOME-", long_nonce), server_, transient_.secret_key);
    if (!plain) return false;
    std::copy_n(plain->begin(), 32, server_transient_.begin());
    cookie.assign(plain->begin() + 32, plain->end());
    return true;
  }
  Bytes initiate(const Bytes& metadata, std::optional<CurveKey> vouched_server = std::nullopt) {
    const Bytes vouch_nonce(16, 7);
    const Bytes vouch = seal(byte_vector(transient_.public_key) + byte_vector(vouched_server.value_or(server_)),
                             nonce_with("VOUCH---", vouch_nonce), server_transient_, client_.secret_key);
    const Bytes plain = byte_vector(client_.public_key) + vouch_nonce + vouch + metadata;
    const Bytes n = be64(++nonce);
    return command(byte_vector("\x08INITIATE") + cookie + n +
                   seal(plain, nonce_with("CurveZMQINITIATE", n), server_transient_, transient_.secret_key));
  }
  // READY's metadata, opened.
  std::optional<Bytes> open_ready(const Bytes& frame) const {
    if (frame.size() < 15) return std::nullopt;
    return open_box(std::span(frame).subspan(15),
                    nonce_with("CurveZMQREADY---", Bytes(frame.begin() + 7, frame.begin() + 15)), server_transient_,
                    transient_.secret_key);
  }
  // One part in a MESSAGE box (box flags: 0x01 more, 0x02 command) as a data frame, as libzmq sends it; `at`
  // reuses a nonce.
  Bytes message(std::uint8_t box_flags, std::span<const std::uint8_t> part, std::optional<std::uint64_t> at = {}) {
    const Bytes n = be64(at ? *at : ++nonce);
    Bytes plain{box_flags};
    plain.insert(plain.end(), part.begin(), part.end());
    const Bytes body = byte_vector("\x07MESSAGE") + n +
                       seal(plain, nonce_with("CurveZMQMESSAGEC", n), server_transient_, transient_.secret_key);
    return zmtp_frame(0x00, std::string(body.begin(), body.end()));
  }
  Bytes message(std::uint8_t box_flags, const std::string& part, std::optional<std::uint64_t> at = {}) {
    return message(box_flags, byte_vector(part), at);
  }
  // A server's MESSAGE box opened: its flags byte, then the part.
  std::optional<Bytes> open_message(const Bytes& frame) const {
    if (frame.size() < 17) return std::nullopt;
    return open_box(std::span(frame).subspan(17),
                    nonce_with("CurveZMQMESSAGES", Bytes(frame.begin() + 9, frame.begin() + 17)), server_transient_,
                    transient_.secret_key);
  }

  Bytes cookie;             // as the WELCOME gave it (a test may change it)
  std::uint64_t nonce = 0;  // the last short nonce used

 private:
  static Bytes command(const Bytes& body) { return zmtp_frame(0x04, std::string(body.begin(), body.end())); }

  CurveKey server_;
  CurveKeyPair client_, transient_;
  CurveKey server_transient_{};
};

}  // namespace swoop::test
