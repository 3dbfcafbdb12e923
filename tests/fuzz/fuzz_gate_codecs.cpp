// libFuzzer target: what a peer puts on the wire before the gate (zmq/gate_codec.h) lets any of it by, as the
// pass-through inspector and the CURVE server session read it, in the chunks the first bytes choose; and the
// session's reading of the socket's side. Random bytes rarely open a box: the handshake's framing is the surface.

#include <cstdint>
#include <memory>
#include <span>

#include "zmq/curve_server_session.h"
#include "zmq/gate_codec.h"

namespace {

std::shared_ptr<const swoop::CurveServerEnd> server_end() {
  auto end = std::make_shared<swoop::CurveServerEnd>();
  end->public_key.fill(9);
  end->secret_key.fill(7);
  end->admits = [](const swoop::CurveKey&) { return true; };
  return end;
}

// Feeds `bytes` in chunks of 1 to 64 bytes, their sizes read from `sizes`; stops at the first refusal.
template <class Feed>
void in_chunks(std::span<const std::uint8_t> bytes, std::span<const std::uint8_t> sizes, Feed&& feed) {
  std::size_t at = 0;
  for (std::size_t i = 0; at < bytes.size(); ++i) {
    const std::size_t n =
        std::min<std::size_t>(bytes.size() - at, 1 + (sizes.empty() ? 63 : sizes[i % sizes.size()] % 64));
    if (!feed(bytes.subspan(at, n))) return;
    at += n;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 4) return 0;
  static const auto end = server_end();
  const std::span<const std::uint8_t> all(data, size);
  const std::span<const std::uint8_t> sizes = all.first(4), rest = all.subspan(4);
  const swoop::MessageBounds bounds{3, 4096, 512};
  for (const auto mechanism : {swoop::ZmtpMechanism::null, swoop::ZmtpMechanism::curve}) {
    const auto codec = swoop::pass_through(bounds, mechanism);
    in_chunks(rest, sizes, [&](auto b) { return codec->from_outside(b); });
  }
  swoop::CurveServerSession outside(end, bounds);
  in_chunks(rest, sizes, [&](auto b) { return outside.from_outside(b); });
  swoop::CurveServerSession inside(end, bounds);
  in_chunks(rest, sizes, [&](auto b) { return inside.from_inside(b); });
  return 0;
}
