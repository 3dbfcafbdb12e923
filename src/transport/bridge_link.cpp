#include "transport/bridge_link.h"

#include <chrono>

#include "core/error.h"

namespace swoop {

namespace {

constexpr std::size_t kMaxDetectionBytes = 1024;

SocketOptions socket_options(std::size_t max_message_bytes, const LinkSecurity& security) {
  SocketOptions options;
  options.max_message_bytes = max_message_bytes;
  return secured(options, security);
}

}  // namespace

BridgeServer::BridgeServer(const std::string& bridge_endpoint, const LinkSecurity& security)
    : socket_(SocketType::rep, bridge_endpoint, socket_options(kMaxBridgeRequestBytes, security),
              GateConfig{MessageBounds{kMaxBridgeRequestParts + kReqEnvelopeParts, kMaxBridgeRequestBytes}}) {}

std::optional<PoseRequest> BridgeServer::wait_for_pose(Milliseconds timeout) {
  auto request = socket_.receive(timeout);
  if (!request) return std::nullopt;
  const Instant received = Instant::now();
  try {
    if (request->size() != 1) {
      throw Error(ErrorCode::malformed_message,
                  "bridge request has " + std::to_string(request->size()) + " parts, expected 1");
    }
    return PoseRequest{decode_pose(as_bytes(request->front())), received};
  } catch (const Error&) {
    reply(encode_nothing());
    throw;
  }
}

void BridgeServer::reply(const std::string& detection) { socket_.send({detection}); }

BridgeClient::BridgeClient(const PeerEndpoint& endpoint, Milliseconds reply_timeout, const LinkSecurity& security)
    : client_(endpoint, reply_timeout, socket_options(kMaxDetectionBytes, security)) {}

std::optional<BridgeReply> BridgeClient::exchange(const DronePose& pose) {
  const auto reply = client_.request({encode_pose(pose)});
  if (!reply) return std::nullopt;
  if (reply->size() != 1) throw Error(ErrorCode::malformed_message, "vision reply is not a single frame");
  return decode_reply(as_bytes(reply->front()));
}

}  // namespace swoop
