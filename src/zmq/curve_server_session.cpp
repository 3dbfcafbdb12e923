#include "zmq/curve_server_session.h"

#include <sodium.h>

#include <algorithm>
#include <cstring>
#include <string_view>

namespace swoop {

namespace {

constexpr std::size_t kGreetingBytes = 64, kSignatureBytes = 10;
constexpr std::size_t kMinorVersionAt = 11, kMechanismAt = 12, kAsServerAt = 32;
constexpr std::uint8_t kMore = 0x01, kLong = 0x02, kCommand = 0x04;
constexpr std::uint8_t kBoxMore = 0x01, kBoxCommand = 0x02;  // a MESSAGE box's own flags byte
constexpr std::size_t kMac = crypto_box_MACBYTES;
constexpr std::size_t kHelloBytes = 200, kInitiateHeaderBytes = 113, kMessageHeaderBytes = 16;
constexpr std::size_t kVouchPlainBytes = 64, kInitiatePlainBytes = 32 + 16 + kVouchPlainBytes + kMac;

using Nonce = std::array<std::uint8_t, crypto_box_NONCEBYTES>;

Nonce nonce_of(std::string_view prefix, std::span<const std::uint8_t> rest) {
  Nonce n{};
  std::memcpy(n.data(), prefix.data(), prefix.size());
  std::copy(rest.begin(), rest.end(), n.begin() + static_cast<std::ptrdiff_t>(prefix.size()));
  return n;
}

std::array<std::uint8_t, 8> big_endian(std::uint64_t v) {
  std::array<std::uint8_t, 8> b{};
  for (int i = 7; i >= 0; --i, v >>= 8) b[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v);
  return b;
}

std::uint64_t read_big_endian(std::span<const std::uint8_t> b) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < 8; ++i) v = (v << 8) | b[i];
  return v;
}

bool is_command(std::span<const std::uint8_t> body, std::string_view name) {
  return body.size() > name.size() && body[0] == name.size() &&
         std::equal(name.begin(), name.end(), body.begin() + 1, [](char a, std::uint8_t b) { return a == b; });
}

// A command that ends in a box: its name (length-prefixed), a nonce, then room for the MAC and `plain_bytes`.
struct SealedCommand {
  std::vector<std::uint8_t> bytes;
  std::size_t box_at = 0;
};
SealedCommand sealed_command(std::string_view name, std::span<const std::uint8_t> nonce, std::size_t plain_bytes) {
  SealedCommand c;
  c.box_at = 1 + name.size() + nonce.size();
  c.bytes.assign(c.box_at + kMac + plain_bytes, 0);
  c.bytes[0] = static_cast<std::uint8_t>(name.size());
  std::memcpy(c.bytes.data() + 1, name.data(), name.size());
  std::copy(nonce.begin(), nonce.end(), c.bytes.begin() + static_cast<std::ptrdiff_t>(1 + name.size()));
  return c;
}

// A ZMTP frame's header: flags (the long-size bit added when the size needs it), the size.
struct FrameHeader {
  std::array<std::uint8_t, 9> bytes{};
  std::size_t size = 2;
  std::span<const std::uint8_t> span() const { return {bytes.data(), size}; }
};
FrameHeader header_of(std::uint8_t flags, std::size_t body_bytes) {
  FrameHeader h;
  if (body_bytes > 255) {
    h.bytes[0] = static_cast<std::uint8_t>(flags | kLong);
    const auto size = big_endian(body_bytes);
    std::copy(size.begin(), size.end(), h.bytes.begin() + 1);
    h.size = 9;
  } else {
    h.bytes[0] = flags;
    h.bytes[1] = static_cast<std::uint8_t>(body_bytes);
  }
  return h;
}

void append_frame(ByteQueue& q, std::uint8_t flags, std::span<const std::uint8_t> body) {
  q.append(header_of(flags, body.size()).span());
  q.append(body);
}

std::array<std::uint8_t, kGreetingBytes> greeting(std::string_view mechanism, std::uint8_t minor, bool as_server) {
  std::array<std::uint8_t, kGreetingBytes> g{};
  g[0] = 0xFF;
  g[9] = 0x7F;
  g[10] = 3;
  g[kMinorVersionAt] = minor;
  std::memcpy(g.data() + kMechanismAt, mechanism.data(), mechanism.size());
  g[kAsServerAt] = as_server ? 1 : 0;
  return g;
}

// A box of a few megabytes need not stay held between frames (ByteQueue lets its storage go likewise).
void release_if_large(std::vector<std::uint8_t>& bytes) {
  if (bytes.capacity() > (1u << 20)) std::vector<std::uint8_t>().swap(bytes);
}

bool sodium_ready() {
  static const bool ready = sodium_init() >= 0;
  return ready;
}

}  // namespace

bool CurveServerSession::FrameReader::feed(
    std::span<const std::uint8_t> bytes, const std::function<bool(std::span<const std::uint8_t>)>& on_greeting,
    const std::function<bool(std::uint8_t, std::span<const std::uint8_t>)>& on_frame) {
  pending_.append(bytes);
  for (;;) {
    const std::span<const std::uint8_t> p = pending_.front();
    if (!greeted_) {
      if (p.size() < kGreetingBytes) return true;
      greeted_ = true;
      if (!on_greeting(p.first(kGreetingBytes))) return false;
      pending_.consume(kGreetingBytes);
      continue;
    }
    if (p.size() < 2) return true;
    const std::size_t header = (p[0] & kLong) ? 9 : 2;
    if (p.size() < header) return true;
    const std::uint64_t size = (p[0] & kLong) ? read_big_endian(p.subspan(1)) : p[1];
    if (p.size() - header < size) return true;
    if (!on_frame(p[0], p.subspan(header, static_cast<std::size_t>(size)))) return false;
    pending_.consume(header + static_cast<std::size_t>(size));
  }
}

CurveServerSession::CurveServerSession(std::shared_ptr<const CurveServerEnd> end, const MessageBounds& bounds)
    : end_(std::move(end)),
      outside_rules_(bounds, ZmtpMechanism::curve),
      plaintext_rules_(bounds),
      greeting_(greeting("CURVE", 1, true)) {
  if (!sodium_ready()) {
    refuse("libsodium did not start");
    return;
  }
  to_outside.append(std::span(greeting_).first(kSignatureBytes));
}

bool CurveServerSession::refuse(std::string why) {
  if (violation_.empty()) violation_ = std::move(why);
  return false;
}

bool CurveServerSession::from_outside(std::span<const std::uint8_t> bytes) {
  if (!violation_.empty()) return false;
  if (stage_ == Stage::refused) return true;  // turned away: nothing more is read
  const std::size_t allowed = outside_rules_.accept(bytes);
  // As libzmq sends it: the signature, the major version once the peer's signature is in, the rest once its
  // major version is; so a peer of another mechanism has sent its own (and is refused for it) before ours.
  const std::size_t seen_before = peer_greeting_seen_;
  peer_greeting_seen_ = std::min(kSignatureBytes + 1, peer_greeting_seen_ + allowed);
  if (seen_before < kSignatureBytes && peer_greeting_seen_ >= kSignatureBytes) {
    to_outside.append(std::span(greeting_).subspan(kSignatureBytes, 1));
  }
  if (seen_before <= kSignatureBytes && peer_greeting_seen_ > kSignatureBytes) {
    to_outside.append(std::span(greeting_).subspan(kSignatureBytes + 1));
  }
  const bool fed = outside_reader_.feed(
      bytes.first(allowed), [this](auto g) { return outside_greeting(g); },
      [this](std::uint8_t flags, auto body) { return outside_frame(flags, body); });
  if (!fed) return false;
  return allowed == bytes.size() || refuse(outside_rules_.violation());
}

// The inspector checked the signature, version and mechanism; a CURVE client says it is not the server.
bool CurveServerSession::outside_greeting(std::span<const std::uint8_t> g) {
  if (g[kAsServerAt] != 0) return refuse("CURVE peer says it is a server too");
  stage_ = Stage::hello;
  return to_socket_greeting(g[kMinorVersionAt]);
}

bool CurveServerSession::outside_frame(std::uint8_t flags, std::span<const std::uint8_t> body) {
  (void)flags;  // libzmq sends MESSAGE as a data frame, RFC 26 as a command: either is read
  switch (stage_) {
    case Stage::hello:
      return hello(body);
    case Stage::initiate:
      return initiate(body);
    case Stage::messages:
      return message(body);
    default:
      return true;  // refused: ignored
  }
}

bool CurveServerSession::hello(std::span<const std::uint8_t> body) {
  if (!is_command(body, "HELLO") || body.size() != kHelloBytes) return refuse("CURVE handshake: not a HELLO");
  if (body[6] != 1) return refuse("CURVE HELLO of version " + std::to_string(body[6]) + " (1 is spoken)");
  std::copy_n(body.begin() + 80, kCurveKeyBytes, client_transient_.begin());
  const auto short_nonce = body.subspan(112, 8);
  peer_nonce_ = read_big_endian(short_nonce);
  std::array<std::uint8_t, 64> zeros{};
  const Nonce n = nonce_of("CurveZMQHELLO---", short_nonce);
  if (crypto_box_open_easy(zeros.data(), body.data() + 120, 80, n.data(), client_transient_.data(),
                           end_->secret_key.data()) != 0) {
    return refuse("CURVE HELLO not sealed for this server's key");
  }
  // WELCOME: this connection's transient key and a cookie, sealed for the client's transient key. The session
  // keeps its state, so the cookie is random bytes that INITIATE must return.
  crypto_box_keypair(transient_public_.data(), transient_secret_.data());
  randombytes_buf(cookie_.data(), cookie_.size());
  std::array<std::uint8_t, 16> long_nonce{};
  randombytes_buf(long_nonce.data(), long_nonce.size());
  std::array<std::uint8_t, 128> plain{};
  std::copy(transient_public_.begin(), transient_public_.end(), plain.begin());
  std::copy(cookie_.begin(), cookie_.end(), plain.begin() + 32);
  SealedCommand welcome = sealed_command("WELCOME", long_nonce, plain.size());
  const Nonce wn = nonce_of("WELCOME-", long_nonce);
  if (crypto_box_easy(welcome.bytes.data() + welcome.box_at, plain.data(), plain.size(), wn.data(),
                      client_transient_.data(), end_->secret_key.data()) != 0 ||
      crypto_box_beforenm(shared_.data(), client_transient_.data(), transient_secret_.data()) != 0) {
    return refuse("CURVE HELLO with a transient key no box can be made for");
  }
  append_frame(to_outside, kCommand, welcome.bytes);
  stage_ = Stage::initiate;
  return true;
}

bool CurveServerSession::initiate(std::span<const std::uint8_t> body) {
  if (!is_command(body, "INITIATE") || body.size() < kInitiateHeaderBytes + kMac + kInitiatePlainBytes) {
    return refuse("CURVE handshake: not an INITIATE");
  }
  if (sodium_memcmp(body.data() + 9, cookie_.data(), cookie_.size()) != 0) {
    return refuse("CURVE INITIATE with a cookie this server did not give");
  }
  if (!open_from_client(body, kInitiateHeaderBytes, "INITIATE", "CurveZMQINITIATE")) return false;
  CurveKey client{};
  std::copy_n(plain_.begin(), kCurveKeyBytes, client.begin());
  // The vouch: the client's permanent key sealed C' and S for S', which only that key's owner can do.
  std::array<std::uint8_t, kVouchPlainBytes> vouch{};
  const Nonce vn = nonce_of("VOUCH---", std::span(plain_).subspan(32, 16));
  if (crypto_box_open_easy(vouch.data(), plain_.data() + 48, kVouchPlainBytes + kMac, vn.data(), client.data(),
                           transient_secret_.data()) != 0 ||
      sodium_memcmp(vouch.data(), client_transient_.data(), kCurveKeyBytes) != 0 ||
      sodium_memcmp(vouch.data() + 32, end_->public_key.data(), kCurveKeyBytes) != 0) {
    return refuse("CURVE INITIATE's vouch does not hold");
  }
  if (!end_->admits(client)) {
    // As libzmq answers a ZAP refusal: ERROR with the status code, then the connection closes.
    static constexpr std::array<std::uint8_t, 10> kError{5, 'E', 'R', 'R', 'O', 'R', 3, '4', '0', '0'};
    append_frame(to_outside, kCommand, kError);
    stage_ = Stage::refused;
    return true;
  }
  client_metadata_.emplace(plain_.begin() + static_cast<std::ptrdiff_t>(kInitiatePlainBytes), plain_.end());
  return finish_handshake();
}

// READY both ways once the client has proved itself and the socket has said its own metadata.
bool CurveServerSession::finish_handshake() {
  if (!client_metadata_ || !socket_metadata_ || stage_ == Stage::messages) return true;
  if (!seal_to_client("READY", "CurveZMQREADY---", *socket_metadata_, kCommand)) return false;
  const SealedCommand plain_ready = sealed_command("READY", *client_metadata_, 0);  // no box: the MAC's room cut
  stage_ = Stage::messages;
  return to_socket(kCommand, std::span(plain_ready.bytes).first(plain_ready.box_at));
}

bool CurveServerSession::message(std::span<const std::uint8_t> body) {
  if (!is_command(body, "MESSAGE") || body.size() < kMessageHeaderBytes + kMac + 1) {
    return refuse("CURVE: not a MESSAGE after the handshake");
  }
  if (!open_from_client(body, kMessageHeaderBytes, "MESSAGE", "CurveZMQMESSAGEC")) return false;
  const std::uint8_t box_flags = plain_[0];
  if ((box_flags & ~(kBoxMore | kBoxCommand)) != 0) return refuse("CURVE MESSAGE with unknown flag bits");
  const auto flags =
      static_cast<std::uint8_t>(((box_flags & kBoxMore) ? kMore : 0) | ((box_flags & kBoxCommand) ? kCommand : 0));
  const bool passed = to_socket(flags, std::span(plain_).subspan(1));
  release_if_large(plain_);
  return passed;
}

bool CurveServerSession::to_socket_greeting(std::uint8_t minor_version) {
  const auto g = greeting("NULL", minor_version, false);
  if (plaintext_rules_.accept(g) != g.size()) return refuse(plaintext_rules_.violation());
  to_inside.append(g);
  return true;
}

// What goes to the socket is held to the plain-text bounds, header first, as the gate holds a plain peer.
bool CurveServerSession::to_socket(std::uint8_t flags, std::span<const std::uint8_t> body) {
  const FrameHeader header = header_of(flags, body.size());
  if (plaintext_rules_.accept(header.span()) != header.size || plaintext_rules_.accept(body) != body.size()) {
    return refuse(plaintext_rules_.violation());
  }
  to_inside.append(header.span());
  to_inside.append(body);
  return true;
}

bool CurveServerSession::from_inside(std::span<const std::uint8_t> bytes) {
  if (!violation_.empty()) return false;
  return inside_reader_.feed(
      bytes, [](auto) { return true; },  // the socket's own greeting: NULL, as it was made
      [this](std::uint8_t flags, auto body) { return inside_frame(flags, body); });
}

bool CurveServerSession::inside_frame(std::uint8_t flags, std::span<const std::uint8_t> body) {
  if (stage_ == Stage::refused) return true;
  if (stage_ != Stage::messages) {
    if (!(flags & kCommand) || !is_command(body, "READY")) {
      return refuse("the ZeroMQ socket behind the gate refused the peer's handshake");
    }
    socket_metadata_.emplace(body.begin() + 6, body.end());
    return finish_handshake();
  }
  plain_.resize(1 + body.size());
  plain_[0] = static_cast<std::uint8_t>(((flags & kMore) ? kBoxMore : 0) | ((flags & kCommand) ? kBoxCommand : 0));
  std::copy(body.begin(), body.end(), plain_.begin() + 1);
  const bool sealed = seal_to_client("MESSAGE", "CurveZMQMESSAGES", plain_, 0);  // a data frame, as libzmq sends it
  release_if_large(plain_);
  return sealed;
}

// The box after `header_bytes` of a client's command (its short nonce the header's last 8 bytes, after the last
// one), opened into plain_.
bool CurveServerSession::open_from_client(std::span<const std::uint8_t> body, std::size_t header_bytes,
                                          const char* what, std::string_view nonce_prefix) {
  const auto short_nonce = body.subspan(header_bytes - 8, 8);
  const std::uint64_t nonce = read_big_endian(short_nonce);
  if (nonce <= peer_nonce_) return refuse(std::string("CURVE ") + what + " nonce not after the last one (a replay)");
  peer_nonce_ = nonce;
  const std::size_t box = body.size() - header_bytes;
  plain_.resize(box - kMac);
  const Nonce n = nonce_of(nonce_prefix, short_nonce);
  if (crypto_box_open_easy_afternm(plain_.data(), body.data() + header_bytes, box, n.data(), shared_.data()) != 0) {
    return refuse(std::string("CURVE ") + what + " does not open with this connection's keys");
  }
  return true;
}

// `plain` sealed for the client in a command `name` with the next short nonce, as a frame to it.
bool CurveServerSession::seal_to_client(std::string_view name, std::string_view nonce_prefix,
                                        std::span<const std::uint8_t> plain, std::uint8_t frame_flags) {
  const auto nonce = big_endian(++own_nonce_);
  SealedCommand c = sealed_command(name, nonce, plain.size());
  const Nonce n = nonce_of(nonce_prefix, nonce);
  if (crypto_box_easy_afternm(c.bytes.data() + c.box_at, plain.data(), plain.size(), n.data(), shared_.data()) != 0) {
    return refuse("CURVE " + std::string(name) + " could not be sealed");
  }
  append_frame(to_outside, frame_flags, c.bytes);
  return true;
}

}  // namespace swoop
