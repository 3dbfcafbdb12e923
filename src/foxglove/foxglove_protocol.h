#pragma once
// The Foxglove WebSocket protocol (subprotocol foxglove.websocket.v1,
// https://github.com/foxglove/ws-protocol/blob/main/docs/spec.md) without its
// sockets: the server's JSON messages, the head of a binary message-data
// frame, the subprotocol a client offers, and one viewer's subscriptions as its
// requests change them. foxglove_server.h carries these over Boost.Beast.

#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace swoop {

inline constexpr const char* kFoxgloveSubprotocol = "foxglove.websocket.v1";

struct FoxgloveChannel {
  std::string topic;
  std::string encoding;         // "protobuf", "json"
  std::string schema_name;      // "foxglove.CompressedImage"
  std::string schema;           // protobuf: a FileDescriptorSet, base64; json: the JSON Schema text
  std::string schema_encoding;  // "protobuf", "jsonschema"
};

using ChannelId = std::uint32_t;  // an index into the server's channels

// The server's text messages, as sent: serverInfo (no capabilities), advertise (channel ids are their indexes),
// and status at level 2 (error), the answer to a request that is refused.
std::string server_info_message(const std::string& name, const std::string& session_id);
std::string advertise_message(const std::vector<FoxgloveChannel>& channels);
std::string error_status_message(const std::string& text);

// Opcode 1, the subscription id and the timestamp, little-endian: the 13 bytes before a message's payload.
std::string message_data_head(std::uint32_t subscription_id, std::uint64_t timestamp_ns);

// Whether a Sec-WebSocket-Protocol header's comma-separated list offers kFoxgloveSubprotocol.
bool offers_foxglove_subprotocol(std::string_view offered);

// Whether a WebSocket upgrade with this Origin header may be served. A browser always sends Origin, and a page from
// another site must not read the camera through a viewer's browser: allowed are no Origin (not a browser's page:
// Foxglove's desktop app, WebSocket libraries), the server's own page (Origin "http://" + Host, with Host an IP
// address or localhost, so that a name rebound to this machine's address is not its own), and `allowed` (exact
// origins, e.g. "https://app.foxglove.dev").
bool origin_may_connect(std::string_view origin, std::string_view host, const std::vector<std::string>& allowed);

// A view's token: what a viewer shows to be let in, in the request target's query ("/?token=..."), since a browser
// cannot add headers to a WebSocket. Its rules, for whoever makes one: 16 or more characters of A-Z a-z 0-9 - _ . ~
// (nothing a URL must escape). Throws swoop::Error(invalid_config) for one that breaks them.
void check_view_token(std::string_view token);
// Whether the request target carries `token` as its query's "token" (compared in time independent of where the two
// differ); true whenever `token` is empty (no token asked for).
bool carries_view_token(std::string_view target, std::string_view token);
// The target without its query: "/?token=x" -> "/".
std::string_view target_path(std::string_view target);

// One viewer's subscriptions, by the ids the viewer chose. A viewer subscribes to a channel at most once.
class FoxgloveSubscriptions {
 public:
  // A subscription to `channel` made (+1) or ended (-1): the server counts the subscribers of each channel.
  using OnChange = std::function<void(ChannelId channel, int change)>;

  explicit FoxgloveSubscriptions(std::size_t channel_count) : channel_count_(channel_count) {}

  // Applies one text request (subscribe, unsubscribe); what it refuses, one line each (the server answers each
  // with a status): not JSON, an unknown op, a malformed subscription, an unknown channel, an id in use, a
  // second subscription to a channel, an id that is not subscribed. The parts that are valid take effect.
  std::vector<std::string> apply(const std::string& request, const OnChange& changed);
  // The subscription id that gets the channel's messages, if any (a viewer subscribes to a channel once).
  std::optional<std::uint32_t> id_of(ChannelId channel) const;
  // Ends every subscription: the viewer is gone.
  void clear(const OnChange& changed);
  std::size_t size() const { return channel_of_.size(); }

 private:
  void subscribe(const nlohmann::json& subscriptions, const OnChange& changed, std::vector<std::string>& refused);
  void unsubscribe(const nlohmann::json& ids, const OnChange& changed, std::vector<std::string>& refused);

  std::size_t channel_count_;
  std::map<std::uint32_t, ChannelId> channel_of_;
};

}  // namespace swoop
