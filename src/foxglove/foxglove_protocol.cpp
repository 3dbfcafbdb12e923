#include "foxglove/foxglove_protocol.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "codec/little_endian.h"
#include "core/error.h"

namespace swoop {

using Json = nlohmann::json;

namespace {

constexpr std::uint8_t kMessageDataOpcode = 0x01;

}  // namespace

std::string server_info_message(const std::string& name, const std::string& session_id) {
  return Json{{"op", "serverInfo"},
              {"name", name},
              {"capabilities", Json::array()},
              {"metadata", Json::object()},
              {"sessionId", session_id}}
      .dump();
}

std::string advertise_message(const std::vector<FoxgloveChannel>& channels) {
  Json list = Json::array();
  for (std::size_t id = 0; id < channels.size(); ++id) {
    const FoxgloveChannel& c = channels[id];
    list.push_back({{"id", id},
                    {"topic", c.topic},
                    {"encoding", c.encoding},
                    {"schemaName", c.schema_name},
                    {"schema", c.schema},
                    {"schemaEncoding", c.schema_encoding}});
  }
  return Json{{"op", "advertise"}, {"channels", list}}.dump();
}

std::string error_status_message(const std::string& text) {
  return Json{{"op", "status"}, {"level", 2}, {"message", text}}.dump();
}

std::string message_data_head(std::uint32_t subscription_id, std::uint64_t timestamp_ns) {
  std::string head(13, '\0');
  head[0] = static_cast<char>(kMessageDataOpcode);
  put_u32(reinterpret_cast<std::uint8_t*>(head.data()) + 1, subscription_id);
  put_u64(reinterpret_cast<std::uint8_t*>(head.data()) + 5, timestamp_ns);
  return head;
}

bool offers_foxglove_subprotocol(std::string_view offered) {
  std::size_t start = 0;
  while (start <= offered.size()) {
    const std::size_t end = std::min(offered.find(',', start), offered.size());
    std::string item(offered.substr(start, end - start));
    std::erase(item, ' ');
    if (item == kFoxgloveSubprotocol) return true;
    start = end + 1;
  }
  return false;
}

namespace {

// An IPv4 or bracketed IPv6 literal, or localhost, with an optional port: a Host no DNS name can stand for.
bool is_address_host(std::string_view host) {
  if (host.starts_with('[')) return host.find(']') != std::string_view::npos;
  const std::string_view name = host.substr(0, host.find(':'));
  if (name == "localhost") return true;
  return !name.empty() && name.find_first_not_of("0123456789.") == std::string_view::npos;
}

}  // namespace

bool origin_may_connect(std::string_view origin, std::string_view host, const std::vector<std::string>& allowed) {
  if (origin.empty()) return true;
  if (is_address_host(host) && origin.starts_with("http://") && origin.substr(7) == host) return true;
  return std::find(allowed.begin(), allowed.end(), origin) != allowed.end();
}

void check_view_token(std::string_view token) {
  const bool url_safe = std::all_of(token.begin(), token.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' || c == '~';
  });
  if (token.size() < 16 || !url_safe) {
    throw Error(ErrorCode::invalid_config, "a view token is 16 or more characters of A-Z a-z 0-9 - _ . ~ (one of " +
                                               std::to_string(token.size()) + " characters given" +
                                               (url_safe ? ")" : ", some of them not those)"));
  }
}

std::string_view target_path(std::string_view target) { return target.substr(0, target.find('?')); }

bool carries_view_token(std::string_view target, std::string_view token) {
  if (token.empty()) return true;
  const auto query = target.find('?');
  if (query == std::string_view::npos) return false;
  for (std::string_view rest = target.substr(query + 1); !rest.empty();) {
    const auto amp = rest.find('&');
    const std::string_view pair = rest.substr(0, amp);
    rest = amp == std::string_view::npos ? std::string_view() : rest.substr(amp + 1);
    if (!pair.starts_with("token=")) continue;
    const std::string_view given = pair.substr(6);
    unsigned char differ = given.size() == token.size() ? 0 : 1;
    for (std::size_t i = 0; i < token.size(); ++i) {
      differ |= static_cast<unsigned char>(token[i] ^ (i < given.size() ? given[i] : 0));
    }
    return differ == 0;
  }
  return false;
}

std::vector<std::string> FoxgloveSubscriptions::apply(const std::string& text, const OnChange& changed) {
  std::vector<std::string> refused;
  const Json request = Json::parse(text, nullptr, false);
  if (!request.is_object() || !request.contains("op") || !request["op"].is_string()) {
    return {"not a JSON object with an \"op\""};
  }
  const std::string op = request["op"];
  if (op == "subscribe") {
    subscribe(request.value("subscriptions", Json::array()), changed, refused);
  } else if (op == "unsubscribe") {
    unsubscribe(request.value("subscriptionIds", Json::array()), changed, refused);
  } else {
    refused.push_back("unsupported op \"" + op + "\"");
  }
  return refused;
}

void FoxgloveSubscriptions::subscribe(const Json& subscriptions, const OnChange& changed,
                                      std::vector<std::string>& refused) {
  if (!subscriptions.is_array()) return refused.push_back("subscribe: \"subscriptions\" is not an array");
  for (const Json& s : subscriptions) {
    if (!s.is_object() || !s.contains("id") || !s["id"].is_number_unsigned() || !s.contains("channelId") ||
        !s["channelId"].is_number_unsigned()) {
      refused.push_back("subscribe: each subscription needs unsigned \"id\" and \"channelId\"");
      continue;
    }
    const auto id = s["id"].get<std::uint64_t>(), channel = s["channelId"].get<std::uint64_t>();
    if (channel >= channel_count_ || id > UINT32_MAX) {
      refused.push_back("subscribe: no channel " + std::to_string(channel));
    } else if (channel_of_.contains(static_cast<std::uint32_t>(id))) {
      refused.push_back("subscribe: subscription id " + std::to_string(id) + " is in use");
    } else if (id_of(static_cast<ChannelId>(channel))) {
      refused.push_back("subscribe: already subscribed to channel " + std::to_string(channel));
    } else {
      channel_of_[static_cast<std::uint32_t>(id)] = static_cast<ChannelId>(channel);
      changed(static_cast<ChannelId>(channel), +1);
    }
  }
}

void FoxgloveSubscriptions::unsubscribe(const Json& ids, const OnChange& changed, std::vector<std::string>& refused) {
  if (!ids.is_array()) return refused.push_back("unsubscribe: \"subscriptionIds\" is not an array");
  for (const Json& id : ids) {
    const auto found = id.is_number_unsigned() && id.get<std::uint64_t>() <= UINT32_MAX
                           ? channel_of_.find(static_cast<std::uint32_t>(id.get<std::uint64_t>()))
                           : channel_of_.end();
    if (found == channel_of_.end()) {
      refused.push_back("unsubscribe: no subscription " + id.dump());
      continue;
    }
    changed(found->second, -1);
    channel_of_.erase(found);
  }
}

std::optional<std::uint32_t> FoxgloveSubscriptions::id_of(ChannelId channel) const {
  for (const auto& [id, subscribed] : channel_of_) {
    if (subscribed == channel) return id;
  }
  return std::nullopt;
}

void FoxgloveSubscriptions::clear(const OnChange& changed) {
  for (const auto& [id, channel] : channel_of_) changed(channel, -1);
  channel_of_.clear();
}

}  // namespace swoop
