// The Foxglove WebSocket protocol without sockets: the server's messages as the specification spells them, the
// message-data head byte for byte, and one viewer's subscriptions under good and bad requests.

#include "foxglove/foxglove_protocol.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/test_data.h"

namespace swoop {
namespace {

using Json = nlohmann::json;

// Each change as (channel, +1 or -1), in order.
struct Changes {
  std::vector<std::pair<ChannelId, int>> seen;
  FoxgloveSubscriptions::OnChange hook() {
    return [this](ChannelId channel, int change) { seen.emplace_back(channel, change); };
  }
};

TEST(FoxgloveProtocol, ServerInfoAndAdvertiseAsTheSpecificationSpellsThem) {
  const Json info = Json::parse(server_info_message("swoop", "42"));
  EXPECT_EQ(info, (Json{{"op", "serverInfo"},
                        {"name", "swoop"},
                        {"capabilities", Json::array()},
                        {"metadata", Json::object()},
                        {"sessionId", "42"}}));
  const Json advertise = Json::parse(advertise_message(
      {{"/a", "json", "A", "{}", "jsonschema"}, {"/b", "protobuf", "foxglove.B", "AAEC", "protobuf"}}));
  ASSERT_EQ(advertise.at("channels").size(), 2u);
  EXPECT_EQ(advertise.at("op"), "advertise");
  EXPECT_EQ(advertise.at("channels")[1], (Json{{"id", 1},
                                               {"topic", "/b"},
                                               {"encoding", "protobuf"},
                                               {"schemaName", "foxglove.B"},
                                               {"schema", "AAEC"},
                                               {"schemaEncoding", "protobuf"}}));
  EXPECT_EQ(Json::parse(error_status_message("no")), (Json{{"op", "status"}, {"level", 2}, {"message", "no"}}));
}

TEST(FoxgloveProtocol, MessageDataHeadIsOpcodeIdAndTimestampLittleEndian) {
  const std::string head = message_data_head(0x04030201u, 0x0c0b0a0908070605ull);
  EXPECT_EQ(head, std::string("\x01\x01\x02\x03\x04\x05\x06\x07\x08\x09\x0a\x0b\x0c", 13));
}

TEST(FoxgloveProtocol, TheSubprotocolIsFoundInAnOfferedList) {
  EXPECT_TRUE(offers_foxglove_subprotocol("foxglove.websocket.v1"));
  EXPECT_TRUE(offers_foxglove_subprotocol("x, foxglove.websocket.v1 ,y"));
  EXPECT_FALSE(offers_foxglove_subprotocol(""));
  EXPECT_FALSE(offers_foxglove_subprotocol("foxglove.websocket.v2"));
  EXPECT_FALSE(offers_foxglove_subprotocol("foxglove.websocket.v1x"));
}

TEST(FoxgloveSubscriptions, SubscribeRoutesAChannelToItsIdAndUnsubscribeEndsIt) {
  FoxgloveSubscriptions s(2);
  Changes changes;
  EXPECT_TRUE(
      s.apply(R"({"op":"subscribe","subscriptions":[{"id":7,"channelId":1},{"id":9,"channelId":0}]})", changes.hook())
          .empty());
  EXPECT_EQ(s.id_of(1), 7u);
  EXPECT_EQ(s.id_of(0), 9u);
  EXPECT_TRUE(s.apply(R"({"op":"unsubscribe","subscriptionIds":[7]})", changes.hook()).empty());
  EXPECT_FALSE(s.id_of(1));
  s.clear(changes.hook());
  EXPECT_EQ(s.size(), 0u);
  EXPECT_EQ(changes.seen, (std::vector<std::pair<ChannelId, int>>{{1, +1}, {0, +1}, {1, -1}, {0, -1}}));
}

TEST(FoxgloveSubscriptions, EachBadPartIsRefusedAndTheGoodOnesTakeEffect) {
  FoxgloveSubscriptions s(2);
  Changes changes;
  const auto refused = s.apply(R"({"op":"subscribe","subscriptions":[
      {"id":1,"channelId":5}, {"id":-1,"channelId":0}, {"id":2,"channelId":0}, {"id":2,"channelId":1},
      {"id":3,"channelId":0}, {"id":4294967296,"channelId":1}]})",
                               changes.hook());
  ASSERT_EQ(refused.size(), 5u);
  EXPECT_EQ(refused[0], "subscribe: no channel 5");
  EXPECT_EQ(refused[1], "subscribe: each subscription needs unsigned \"id\" and \"channelId\"");
  EXPECT_EQ(refused[2], "subscribe: subscription id 2 is in use");
  EXPECT_EQ(refused[3], "subscribe: already subscribed to channel 0");
  EXPECT_EQ(refused[4], "subscribe: no channel 1");  // an id over 32 bits
  EXPECT_EQ(s.id_of(0), 2u);
  EXPECT_EQ(changes.seen.size(), 1u);
  EXPECT_EQ(s.apply(R"({"op":"unsubscribe","subscriptionIds":[8, "x"]})", changes.hook()),
            (std::vector<std::string>{"unsubscribe: no subscription 8", "unsubscribe: no subscription \"x\""}));
}

TEST(FoxgloveSubscriptions, RequestsThatAreNotTheProtocolAreRefusedWhole) {
  FoxgloveSubscriptions s(1);
  Changes changes;
  for (const char* bad : {"not json", "[1]", R"({"op":3})", R"({"nop":"subscribe"})"}) {
    EXPECT_EQ(s.apply(bad, changes.hook()), std::vector<std::string>{"not a JSON object with an \"op\""}) << bad;
  }
  EXPECT_EQ(s.apply(R"({"op":"advertise"})", changes.hook()), std::vector<std::string>{"unsupported op \"advertise\""});
  EXPECT_EQ(s.apply(R"({"op":"subscribe","subscriptions":{}})", changes.hook()),
            std::vector<std::string>{"subscribe: \"subscriptions\" is not an array"});
  EXPECT_EQ(s.apply(R"({"op":"unsubscribe","subscriptionIds":1})", changes.hook()),
            std::vector<std::string>{"unsubscribe: \"subscriptionIds\" is not an array"});
  EXPECT_TRUE(changes.seen.empty());
}

TEST(FoxgloveProtocol, OnlyTheServersOwnPageAndAllowedOriginsMayConnect) {
  const std::vector<std::string> allowed{"https://app.foxglove.dev"};
  EXPECT_TRUE(origin_may_connect("", "127.0.0.1:8765", allowed));  // not a browser's page
  EXPECT_TRUE(origin_may_connect("http://127.0.0.1:8765", "127.0.0.1:8765", allowed));
  EXPECT_TRUE(origin_may_connect("http://localhost:8765", "localhost:8765", allowed));
  EXPECT_TRUE(origin_may_connect("http://[::1]:8765", "[::1]:8765", allowed));
  EXPECT_TRUE(origin_may_connect("https://app.foxglove.dev", "127.0.0.1:8765", allowed));
  EXPECT_FALSE(origin_may_connect("http://evil.example", "127.0.0.1:8765", allowed));
  EXPECT_FALSE(origin_may_connect("http://127.0.0.1:9999", "127.0.0.1:8765", allowed));  // another port's page
  EXPECT_FALSE(origin_may_connect("https://app.foxglove.dev.evil", "127.0.0.1:8765", allowed));
  // A name rebound to this machine's address: Origin and Host agree, and it is still not the server's own page.
  EXPECT_FALSE(origin_may_connect("http://evil.example:8765", "evil.example:8765", allowed));
}

TEST(FoxgloveProtocol, AViewTokenIsFoundInTheQueryAndOnlyTheWholeTokenLetsIn) {
  const std::string token = "Abcdefghij-0123456789_.~";
  EXPECT_TRUE(carries_view_token("/?token=" + token, token));
  EXPECT_TRUE(carries_view_token("/?x=1&token=" + token + "&y=2", token));
  EXPECT_FALSE(carries_view_token("/", token));
  EXPECT_FALSE(carries_view_token("/?token=", token));
  EXPECT_FALSE(carries_view_token("/?token=" + token.substr(0, 10), token)) << "a prefix";
  EXPECT_FALSE(carries_view_token("/?token=" + token + "x", token)) << "longer";
  EXPECT_FALSE(carries_view_token("/?xtoken=" + token, token));
  EXPECT_TRUE(carries_view_token("/", "")) << "no token asked for";
  EXPECT_EQ(target_path("/?token=" + token), "/");
  EXPECT_EQ(target_path("/favicon.ico"), "/favicon.ico");
  EXPECT_NO_THROW(check_view_token(token));
  for (const char* weak : {"short", "sixteen chars ok", "with/slash/in/it/long", ""}) {
    EXPECT_EQ(test::error_code_of([&] { check_view_token(weak); }), ErrorCode::invalid_config) << weak;
  }
}

}  // namespace
}  // namespace swoop
