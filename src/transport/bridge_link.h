#pragma once
// Both ends of the bridge link (REFERENCE.md, wire protocol 1). The flight-side
// bridge binds a REQ socket (tcp://*:2222) and sends the drone pose; the vision
// side connects a REP socket to it and answers each pose with the target,
// "Nothing" or "closing". Unlike the original, neither end waits unbounded.

#include <cstdint>
#include <optional>

#include "core/clock.h"
#include "core/endpoints.h"
#include "geometry/mounting.h"
#include "wire/detection_message.h"
#include "curve/link_security.h"
#include "zmq/lazy_pirate.h"
#include "zmq/persistent_connection.h"

namespace swoop {

// Requests up to this size reach the decoder and are answered (a Detection is at most 1024 bytes: "Nothing"
// to anything larger); ZeroMQ drops a connection that sends more, before buffering it.
constexpr std::size_t kMaxBridgeRequestBytes = 64u << 10;
constexpr std::size_t kMaxBridgeRequestParts = 8;  // a pose is one; a few more reach the decoder and are answered

struct PoseRequest {
  DronePose pose;
  Instant received;
};

// The vision side.
class BridgeServer {
 public:
  explicit BridgeServer(const std::string& bridge_endpoint, const LinkSecurity& security = PlainText{});

  // The bridge's next pose, or nothing within `timeout`. A request that is not a valid pose is answered
  // "Nothing" at once (so the bridge is never left waiting) and then thrown as swoop::Error
  // (malformed_message for a multipart request; decode_pose's errors otherwise, oversized_payload above the
  // 1024 bytes of a Detection). Only a request over kMaxBridgeRequestBytes goes unanswered: ZeroMQ drops
  // the connection, and it is reopened.
  std::optional<PoseRequest> wait_for_pose(Milliseconds timeout);
  // Exactly one reply per pose received.
  void reply(const std::string& detection);

  // The link to the bridge is reopened whenever it is lost (persistent_connection.h), and dropped when a
  // request breaks its bounds (zmtp_gate.h): one line for each, since the last call.
  std::vector<std::string> take_link_resets() { return socket_.take_reopens(); }

 private:
  PersistentConnection socket_;
};

// The bridge's side, for the stand-in `swoop bridge`, the tests and benchmarks.
class BridgeClient {
 public:
  BridgeClient(const PeerEndpoint& endpoint, Milliseconds reply_timeout, const LinkSecurity& security = PlainText{});
  // The vision side's reply to this pose, or nothing on timeout (the socket is reopened).
  // Throws decode_reply's errors for a reply that is not a Detection.
  std::optional<BridgeReply> exchange(const DronePose& pose);
  std::string endpoint() const { return client_.endpoint(); }
  int reopen_count() const { return client_.reopen_count(); }

 private:
  LazyPirateClient client_;
};

}  // namespace swoop
