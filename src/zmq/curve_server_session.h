#pragma once
// The server's end of CurveZMQ (RFC 26) over ZMTP 3, for one connection of a gate: the peer's HELLO is answered
// with a WELCOME, its INITIATE proves it holds the secret key of a client public key (the vouch), which the
// server's allow-list is asked about; READY, then every part both ways is a MESSAGE box. Towards the ZeroMQ
// socket behind the gate the connection is plain ZMTP (the NULL mechanism, on a private unix socket), so every
// part the peer sends is plaintext there, held to the same bounds as a plain-text link: parts, bytes in one
// message, command size. libzmq under CURVE can bound only one box, not a message of many.
// Both sides' metadata (socket type, identity) pass between them as they are; so does the peer's ZMTP minor
// version, so libzmq speaks to it as it would directly.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "zmq/gate_codec.h"

namespace swoop {

inline constexpr std::size_t kCurveKeyBytes = 32;
using CurveKey = std::array<std::uint8_t, kCurveKeyBytes>;

struct CurveServerEnd {
  CurveKey public_key{}, secret_key{};
  // Whether a client's permanent public key may connect; the allow-list notes the refusals.
  std::function<bool(const CurveKey& client_public_key)> admits;
};

class CurveServerSession : public GateCodec {
 public:
  CurveServerSession(std::shared_ptr<const CurveServerEnd> end, const MessageBounds& bounds);
  bool from_outside(std::span<const std::uint8_t> bytes) override;
  bool from_inside(std::span<const std::uint8_t> bytes) override;
  bool mid_message() const override { return plaintext_rules_.mid_message(); }
  bool refused() const override { return stage_ == Stage::refused; }
  const std::string& violation() const override { return violation_; }

  // Accumulates ZMTP: the 64-byte greeting, then whole frames.
  class FrameReader {
   public:
    // on_greeting(bytes), then on_frame(flags, body) for each whole frame; false as soon as one is.
    bool feed(std::span<const std::uint8_t> bytes,
              const std::function<bool(std::span<const std::uint8_t>)>& on_greeting,
              const std::function<bool(std::uint8_t, std::span<const std::uint8_t>)>& on_frame);

   private:
    ByteQueue pending_;
    bool greeted_ = false;
  };

 private:
  enum class Stage { greeting, hello, initiate, messages, refused };
  bool outside_greeting(std::span<const std::uint8_t> greeting);
  bool outside_frame(std::uint8_t flags, std::span<const std::uint8_t> body);
  bool hello(std::span<const std::uint8_t> body);
  bool initiate(std::span<const std::uint8_t> body);
  bool message(std::span<const std::uint8_t> body);
  bool inside_frame(std::uint8_t flags, std::span<const std::uint8_t> body);
  bool finish_handshake();
  bool open_from_client(std::span<const std::uint8_t> body, std::size_t header_bytes, const char* what,
                        std::string_view nonce_prefix);
  bool seal_to_client(std::string_view name, std::string_view nonce_prefix, std::span<const std::uint8_t> plain,
                      std::uint8_t frame_flags);
  bool to_socket(std::uint8_t flags, std::span<const std::uint8_t> body);
  bool to_socket_greeting(std::uint8_t minor_version);
  bool refuse(std::string why);

  std::shared_ptr<const CurveServerEnd> end_;
  ZmtpInspector outside_rules_;    // the CURVE stream: greeting, handshake commands, one box at a time
  ZmtpInspector plaintext_rules_;  // what goes to the socket: the plain-text link's bounds
  FrameReader outside_reader_, inside_reader_;
  std::array<std::uint8_t, 64> greeting_;  // ours, sent in three steps
  std::size_t peer_greeting_seen_ = 0;     // of the peer's greeting's first 11 bytes
  Stage stage_ = Stage::greeting;
  CurveKey client_transient_{}, transient_public_{}, transient_secret_{};
  std::array<std::uint8_t, 32> shared_{};  // crypto_box_beforenm(C', s')
  std::array<std::uint8_t, 96> cookie_{};
  std::uint64_t peer_nonce_ = 0, own_nonce_ = 0;
  std::optional<std::vector<std::uint8_t>> socket_metadata_;  // the ZeroMQ socket's READY properties
  std::optional<std::vector<std::uint8_t>> client_metadata_;  // the peer's, once its INITIATE held
  std::vector<std::uint8_t> plain_;                           // a box opened or to be sealed
  std::string violation_;
};

}  // namespace swoop
