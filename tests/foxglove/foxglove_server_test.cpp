// The Foxglove WebSocket server against a Boost.Beast client on loopback: the
// protocol's messages byte for byte, and what a clumsy or hostile viewer gets.
// The official client's view of it is tested end to end (system/live_view_test.cpp).

#include "foxglove/foxglove_server.h"

#include <gtest/gtest.h>

// clang-format off
#include <utility>  // before Asio: Boost 1.74's awaitable.hpp uses std::exchange without it
#include <boost/asio.hpp>
// clang-format on
#include <atomic>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "codec/little_endian.h"
#include "core/error.h"
#include "support/test_data.h"

namespace swoop {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using Json = nlohmann::json;
using namespace std::chrono_literals;

std::vector<FoxgloveChannel> two_channels() {
  return {{"/a", "json", "A", R"({"type": "object"})", "jsonschema"},
          {"/b", "protobuf", "foxglove.B", "AAEC", "protobuf"}};
}

FoxgloveServer::Payload bytes(std::string_view text) { return {text.begin(), text.end()}; }

FoxgloveServerConfig loopback(FoxgloveServerConfig c = {}) {
  c.endpoint = "127.0.0.1:0";
  return c;
}

// A viewer whose every wait ends within a few seconds (async operations run for a bounded time).
class Viewer {
 public:
  // `origin`: the page a browser would say it comes from (none: not a browser); the Host is 127.0.0.1:PORT.
  explicit Viewer(std::uint16_t port, const std::string& subprotocol = kFoxgloveSubprotocol,
                  const std::string& origin = "", const std::string& target = "/") {
    ws_.next_layer().connect({asio::ip::make_address("127.0.0.1"), port});
    ws_.set_option(websocket::stream_base::decorator([subprotocol, origin](websocket::request_type& r) {
      r.set(http::field::sec_websocket_protocol, subprotocol);
      if (!origin.empty()) r.set(http::field::origin, origin);
    }));
    websocket::response_type response;
    ws_.handshake(response, "127.0.0.1:" + std::to_string(port), target, error_);
    accepted_subprotocol_ = std::string(response[http::field::sec_websocket_protocol]);
  }

  beast::error_code error() const { return error_; }
  const std::string& accepted_subprotocol() const { return accepted_subprotocol_; }

  // The next message, or nothing when none came within `wait` or the connection ended.
  std::optional<std::string> read(std::chrono::milliseconds wait = 5s) {
    beast::flat_buffer buffer;
    bool done = false;
    ws_.async_read(buffer, [&](beast::error_code ec, std::size_t) {
      error_ = ec;
      done = true;
    });
    io_.restart();
    io_.run_for(wait);
    if (!done) {
      ws_.next_layer().cancel();
      io_.restart();
      io_.run_for(1s);
      return std::nullopt;
    }
    if (error_) return std::nullopt;
    text_ = ws_.got_text();
    return beast::buffers_to_string(buffer.data());
  }
  Json read_json() {
    const auto m = read();
    EXPECT_TRUE(m && text_) << "expected a text message";
    return m && text_ ? Json::parse(*m) : Json();
  }
  // Message data: subscription id, stamp, payload.
  std::tuple<std::uint32_t, std::uint64_t, std::string> read_data() {
    const auto m = read();
    EXPECT_TRUE(m && !text_ && m->size() >= 13 && (*m)[0] == 0x01) << "expected message data";
    if (!m || m->size() < 13) return {};
    const auto* b = reinterpret_cast<const std::uint8_t*>(m->data());
    return {get_u32(b + 1), get_u64(b + 5), m->substr(13)};
  }
  void send(const std::string& text, bool as_text = true) {
    ws_.text(as_text);
    ws_.write(asio::buffer(text), error_);
  }
  void send_json(const Json& j) { send(j.dump()); }
  void vanish() { ws_.next_layer().close(); }  // no close frame: a peer whose Wi-Fi dropped
  void skip_greeting() {
    read_json();
    read_json();
  }
  void subscribe(std::uint32_t id, ChannelId channel) {
    send_json(Json{{"op", "subscribe"}, {"subscriptions", {{{"id", id}, {"channelId", channel}}}}});
  }
  // Subscribed once this returns: a request after it is answered after the subscription is taken.
  void subscribe_now(std::uint32_t id, ChannelId channel) {
    subscribe(id, channel);
    send(std::string(R"({"op": "ping"})"));
    EXPECT_EQ(read_json()["op"], "status");
  }

 private:
  asio::io_context io_;
  websocket::stream<tcp::socket> ws_{io_};
  beast::error_code error_;
  std::string accepted_subprotocol_;
  bool text_ = false;
};

// A viewer past its greeting (serverInfo, advertise).
struct Greeted : Viewer {
  explicit Greeted(std::uint16_t port) : Viewer(port) { skip_greeting(); }
};

template <class Condition>
bool eventually(Condition condition) {
  for (int i = 0; i < 500; ++i) {
    if (condition()) return true;
    std::this_thread::sleep_for(10ms);
  }
  return false;
}

TEST(FoxgloveServer, ANewViewerGetsServerInfoThenEveryChannelWithItsSchema) {
  FoxgloveServerConfig config = loopback();
  config.name = "test server";
  FoxgloveServer server(config, two_channels());
  Viewer viewer(server.port());
  ASSERT_FALSE(viewer.error()) << viewer.error().message();
  EXPECT_EQ(viewer.accepted_subprotocol(), "foxglove.websocket.v1");
  const Json info = viewer.read_json();
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_EQ(info["name"], "test server");
  EXPECT_TRUE(info["capabilities"].is_array());
  const Json advertise = viewer.read_json();
  EXPECT_EQ(advertise["op"], "advertise");
  ASSERT_EQ(advertise["channels"].size(), 2u);
  EXPECT_EQ(advertise["channels"][1], (Json{{"id", 1},
                                            {"topic", "/b"},
                                            {"encoding", "protobuf"},
                                            {"schemaName", "foxglove.B"},
                                            {"schema", "AAEC"},
                                            {"schemaEncoding", "protobuf"}}));
  EXPECT_TRUE(eventually([&] { return server.counters().viewers_now == 1; }));
}

TEST(FoxgloveServer, ASubscriberGetsMessageDataWithItsSubscriptionIdAndTheStamp) {
  FoxgloveServer server(loopback(), two_channels());
  Greeted viewer(server.port());
  EXPECT_FALSE(server.has_subscribers(1));
  viewer.subscribe_now(7, 1);
  EXPECT_FALSE(server.has_subscribers(0));
  server.publish(0, 1, bytes("nobody reads channel 0"));
  server.publish(1, 1'700'000'000'123'456'789ull, bytes(std::string("\x00\x01payload", 9)));
  const auto [id, stamp, payload] = viewer.read_data();
  EXPECT_EQ(id, 7u);
  EXPECT_EQ(stamp, 1'700'000'000'123'456'789ull);
  EXPECT_EQ(payload, std::string("\x00\x01payload", 9));
  viewer.send_json(Json{{"op", "unsubscribe"}, {"subscriptionIds", {7}}});
  EXPECT_TRUE(eventually([&] { return !server.has_subscribers(1); }));
  server.publish(1, 2, bytes("after unsubscribing"));
  EXPECT_FALSE(viewer.read(300ms)) << "nothing after the unsubscribe";
  EXPECT_EQ(server.counters().messages_sent, 1u);
}

TEST(FoxgloveServer, RefusedRequestsGetAnErrorStatusAndTheViewerIsStillServed) {
  FoxgloveServer server(loopback(), two_channels());
  Greeted viewer(server.port());
  viewer.subscribe(1, 0);
  for (const std::string bad : {R"(not json)", R"({"no": "op"})", R"({"op": "setParameters"})",
                                R"({"op": "subscribe", "subscriptions": [{"id": 2, "channelId": 9}]})",
                                R"({"op": "subscribe", "subscriptions": [{"id": 1, "channelId": 1}]})",
                                R"({"op": "subscribe", "subscriptions": [{"id": 3, "channelId": 0}]})",
                                R"({"op": "subscribe", "subscriptions": [{"id": -1, "channelId": 1}]})",
                                R"({"op": "unsubscribe", "subscriptionIds": [42]})"}) {
    viewer.send(bad);
    const Json status = viewer.read_json();
    EXPECT_EQ(status["op"], "status") << bad;
    EXPECT_EQ(status["level"], 2) << bad;
    EXPECT_FALSE(status["message"].get<std::string>().empty());
  }
  viewer.send("\x01\x00\x00\x00\x00", false);  // client message data: no clientPublish advertised
  EXPECT_EQ(viewer.read_json()["level"], 2);
  EXPECT_EQ(server.counters().requests_refused, 9u);
  EXPECT_FALSE(server.has_subscribers(1)) << "no refused subscription took effect";
  server.publish(0, 5, bytes("still served"));
  EXPECT_EQ(std::get<2>(viewer.read_data()), "still served");
}

// 2,000 bad parts in one request (65 KB): one status, one count, no log line, and the viewer is still served.
TEST(FoxgloveServer, ARequestOfThousandsOfBadPartsCostsOneAnswerAndNoLogLines) {
  std::atomic<int> lines{0};
  FoxgloveServerConfig config = loopback();
  config.log = [&lines](const std::string&) { ++lines; };
  FoxgloveServer server(config, two_channels());
  Greeted viewer(server.port());
  const int connected_lines = lines;
  Json many = Json::array();
  for (int i = 0; i < 2000; ++i) many.push_back({{"id", i}, {"channelId", 9}});
  viewer.send_json(Json{{"op", "subscribe"}, {"subscriptions", many}});
  const Json status = viewer.read_json();
  EXPECT_EQ(status["message"], "subscribe: no channel 9 (and 1999 more refused in this request)");
  EXPECT_EQ(server.counters().requests_refused, 1u);
  EXPECT_EQ(lines - connected_lines, 0);
  viewer.subscribe_now(1, 0);
  server.publish(0, 5, bytes("still served"));
  EXPECT_EQ(std::get<2>(viewer.read_data()), "still served");
}

// Any web page open in a browser on the ground station could otherwise read the camera through ws://127.0.0.1.
TEST(FoxgloveServer, APageOfAnotherOriginIsRefusedAndSaidOnce) {
  std::atomic<int> refusals_said{0};
  FoxgloveServerConfig config = loopback();
  config.allowed_origins = {"https://app.foxglove.dev"};
  config.log = [&](const std::string& line) {
    refusals_said += line.find("refused a viewer from") != std::string::npos;
  };
  FoxgloveServer server(config, two_channels());
  const std::string port = std::to_string(server.port());
  for (int i = 0; i < 3; ++i) {
    Viewer evil(server.port(), kFoxgloveSubprotocol, "http://evil.example");
    EXPECT_TRUE(evil.error()) << "a foreign page's handshake must fail";
  }
  EXPECT_EQ(server.counters().connections_refused, 3u);
  EXPECT_EQ(server.counters().viewers_connected, 0u);
  for (const std::string& origin :
       {std::string(""), "http://127.0.0.1:" + port, std::string("https://app.foxglove.dev")}) {
    Viewer viewer(server.port(), kFoxgloveSubprotocol, origin);
    EXPECT_FALSE(viewer.error()) << origin << ": " << viewer.error().message();
  }
  EXPECT_EQ(refusals_said, 1);
}

// One HTTP request and its response; `upgrade`: a WebSocket upgrade to the Foxglove subprotocol.
http::response<http::string_body> http_get(std::uint16_t port, const std::string& target, bool upgrade = false) {
  asio::io_context io;
  tcp::socket socket(io);
  socket.connect({asio::ip::make_address("127.0.0.1"), port});
  http::request<http::empty_body> request(http::verb::get, target, 11);
  request.set(http::field::host, "127.0.0.1");
  if (upgrade) {
    request.set(http::field::connection, "Upgrade");
    request.set(http::field::upgrade, "websocket");
    request.set(http::field::sec_websocket_version, "13");
    request.set(http::field::sec_websocket_key, "dGhlIHNhbXBsZSBub25jZQ==");
    request.set(http::field::sec_websocket_protocol, kFoxgloveSubprotocol);
  }
  http::write(socket, request);
  beast::flat_buffer buffer;
  http::response<http::string_body> response;
  http::read(socket, buffer, response);
  return response;
}

// With a token, a viewer gets in only with it in its address (what Foxglove and the page can pass); the page,
// which holds no secret, is served either way.
TEST(FoxgloveServer, WithATokenOnlyAViewerThatCarriesItGetsIn) {
  std::atomic<int> refusals_said{0};
  FoxgloveServerConfig config = loopback();
  config.token = "k3Y-of-this-view_0123";
  config.page_html = "<html>page</html>";
  config.log = [&](const std::string& line) {
    refusals_said += line.find("without the view's token") != std::string::npos;
  };
  FoxgloveServer server(config, two_channels());
  for (const std::string target : {"/", "/?token=k3Y-of-this-view_012", "/?token=wrong-token-of-this-view"}) {
    EXPECT_EQ(http_get(server.port(), target, true).result(), http::status::unauthorized) << target;
    EXPECT_TRUE(Viewer(server.port(), kFoxgloveSubprotocol, "", target).error()) << target;
  }
  EXPECT_EQ(http_get(server.port(), "/").result(), http::status::ok) << "the page, to anyone";
  EXPECT_EQ(refusals_said, 1);
  EXPECT_EQ(server.counters().viewers_connected, 0u);
  EXPECT_EQ(http_get(server.port(), "/?token=k3Y-of-this-view_0123", true).result(), http::status::switching_protocols);
  Viewer viewer(server.port(), kFoxgloveSubprotocol, "", "/?token=k3Y-of-this-view_0123");
  EXPECT_FALSE(viewer.error()) << viewer.error().message();
  EXPECT_TRUE(eventually([&] { return server.counters().viewers_connected == 2; }));
  config.token = "weak";
  EXPECT_EQ(test::error_code_of([&] { FoxgloveServer weak(config, two_channels()); }), ErrorCode::invalid_config);
}

TEST(FoxgloveServer, AHandshakeWithoutTheFoxgloveSubprotocolIsRefused) {
  FoxgloveServer server(loopback(), two_channels());
  Viewer viewer(server.port(), "some.other.protocol");
  EXPECT_TRUE(viewer.error());
  EXPECT_TRUE(eventually([&] { return server.counters().connections_refused == 1; }));
  EXPECT_EQ(server.counters().viewers_connected, 0u);
}

TEST(FoxgloveServer, AnOversizedRequestClosesThatViewerOnly) {
  FoxgloveServerConfig config = loopback();
  config.max_request_bytes = 1024;
  FoxgloveServer server(config, two_channels());
  Greeted hostile(server.port()), other(server.port());
  hostile.send(std::string(4096, 'x'));
  EXPECT_FALSE(hostile.read()) << "closed";
  EXPECT_TRUE(eventually([&] { return server.counters().viewers_now == 1; }));
  other.subscribe_now(0, 0);
  server.publish(0, 1, bytes("{}"));
  EXPECT_EQ(std::get<2>(other.read_data()), "{}");
}

TEST(FoxgloveServer, AViewerBeyondTheCapOfSubscribingViewersIsRefused) {
  FoxgloveServerConfig config = loopback();
  config.max_viewers = 2;
  FoxgloveServer server(config, two_channels());
  Greeted first(server.port()), second(server.port());
  first.subscribe_now(1, 0);
  second.subscribe_now(1, 1);
  Viewer third(server.port());
  EXPECT_TRUE(third.error());
  EXPECT_EQ(server.counters().viewers_now, 2u);
  EXPECT_GE(server.counters().connections_refused, 1u);
}

// Eight viewers that answer pings and never subscribe held every slot for good.
TEST(FoxgloveServer, AtTheCapTheIdlestViewerThatSubscribesToNothingMakesRoom) {
  FoxgloveServerConfig config = loopback();
  config.max_viewers = 2;
  FoxgloveServer server(config, two_channels());
  Greeted idle(server.port()), busy(server.port());
  busy.subscribe_now(1, 0);
  Greeted newcomer(server.port());
  EXPECT_FALSE(newcomer.error()) << newcomer.error().message();
  EXPECT_FALSE(idle.read(2s).has_value()) << "the idle viewer's connection ends";
  server.publish(0, 5, bytes("to the subscriber"));
  EXPECT_EQ(std::get<2>(busy.read_data()), "to the subscriber");
}

// Eight connections that send an upgrade a byte at a time held every slot: a real viewer got in 0 of 30 tries.
TEST(FoxgloveServer, SlowHandshakesCannotKeepAViewerOut) {
  FoxgloveServer server(loopback(), two_channels());
  asio::io_context io;
  std::vector<tcp::socket> slow;
  for (std::size_t i = 0; i < FoxgloveServerConfig{}.max_handshakes; ++i) {
    slow.emplace_back(io).connect({asio::ip::make_address("127.0.0.1"), server.port()});
    asio::write(slow.back(), asio::buffer(std::string("GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n")));  // never ends
  }
  std::this_thread::sleep_for(200ms);  // all of them in their handshake
  Greeted viewer(server.port());
  EXPECT_FALSE(viewer.error()) << viewer.error().message();
  EXPECT_EQ(server.counters().viewers_now, 1u);
  char byte = 0;
  beast::error_code ec;
  slow.front().read_some(asio::buffer(&byte, 1), ec);
  EXPECT_TRUE(ec == asio::error::eof || ec == asio::error::connection_reset) << "the oldest handshake made room";
}

TEST(FoxgloveServer, AViewerThatStopsReadingLosesItsOldestMessagesAndNobodyElseWaits) {
  FoxgloveServerConfig config = loopback();
  config.queue_messages = 4;
  FoxgloveServer server(config, two_channels());
  Greeted stalled(server.port()), reader(server.port());
  stalled.subscribe_now(1, 1);
  const int published = 200;
  const std::string megabyte(1 << 20, 'm');
  for (int i = 0; i < published; ++i) server.publish(1, static_cast<std::uint64_t>(i), bytes(megabyte));
  // Queued, in the socket buffers, or dropped: never 200 MB held for a viewer that does not read.
  EXPECT_TRUE(eventually([&] { return server.counters().messages_dropped >= published - 40; }))
      << server.counters().messages_dropped << " dropped";
  reader.subscribe_now(2, 1);
  server.publish(1, 999, bytes("newest"));
  for (int i = 0; i < 10; ++i) {
    const auto [id, stamp, payload] = reader.read_data();
    if (payload == "newest") {
      EXPECT_EQ(id, 2u);
      return;
    }
  }
  ADD_FAILURE() << "the reading viewer never got the newest message";
}

TEST(FoxgloveServer, AViewerThatVanishesInTheMiddleOfAWriteLeavesTheOthersServed) {
  FoxgloveServer server(loopback(), two_channels());
  Greeted vanishing(server.port()), reader(server.port());
  vanishing.subscribe_now(1, 1);
  const std::string megabyte(1 << 20, 'm');
  for (int i = 0; i < 20; ++i) server.publish(1, static_cast<std::uint64_t>(i), bytes(megabyte));
  ASSERT_TRUE(eventually([&] { return server.counters().messages_sent >= 1; }));
  vanishing.vanish();
  EXPECT_TRUE(eventually([&] { return server.counters().viewers_now == 1 && !server.has_subscribers(1); }));
  reader.subscribe_now(3, 1);
  server.publish(1, 21, bytes("after"));
  EXPECT_EQ(std::get<2>(reader.read_data()), "after");
}

TEST(FoxgloveServer, ThePageIsServedAtTheRootAndNothingElse) {
  FoxgloveServerConfig config = loopback();
  config.page_html = "<html>swoop</html>";
  FoxgloveServer server(config, two_channels());
  const auto get = [&](const char* target) { return http_get(server.port(), target); };
  const auto page = get("/");
  EXPECT_EQ(page.result(), http::status::ok);
  EXPECT_EQ(page.body(), "<html>swoop</html>");
  EXPECT_EQ(page[http::field::content_type], "text/html; charset=utf-8");
  EXPECT_EQ(get("/etc/passwd").result(), http::status::not_found);
  EXPECT_EQ(get("/favicon.ico").result(), http::status::no_content);  // no console error on every load
  EXPECT_EQ(server.counters().pages_served, 1u);
}

TEST(FoxgloveServer, AConnectionThatSendsNothingIsClosedAfterTheHandshakeTimeout) {
  FoxgloveServerConfig config = loopback();
  config.handshake_timeout_s = 0.2;
  config.max_handshakes = 1;
  FoxgloveServer server(config, two_channels());
  asio::io_context io;
  tcp::socket silent(io);
  silent.connect({asio::ip::make_address("127.0.0.1"), server.port()});
  char byte = 0;
  beast::error_code ec;
  silent.read_some(asio::buffer(&byte, 1), ec);  // returns when the server closes it
  EXPECT_EQ(ec, asio::error::eof);
  // Its place is free again.
  EXPECT_TRUE(eventually([&] {
    Viewer viewer(server.port());
    return !viewer.error();
  }));
}

TEST(FoxgloveServer, EndpointsItCannotUseAreNamedErrors) {
  for (const char* bad : {"8765", "127.0.0.1:", "127.0.0.1:http", "127.0.0.1:70000", ":8765"}) {
    FoxgloveServerConfig config;
    config.endpoint = bad;
    try {
      FoxgloveServer server(config, two_channels());
      ADD_FAILURE() << bad << " accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::invalid_argument) << bad;
    }
  }
  FoxgloveServer first(loopback(), two_channels());
  FoxgloveServerConfig taken;
  taken.endpoint = "127.0.0.1:" + std::to_string(first.port());
  try {
    FoxgloveServer second(taken, two_channels());
    ADD_FAILURE() << "a port in use accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::socket_error);
    EXPECT_NE(std::string(e.what()).find(taken.endpoint), std::string::npos);
  }
  FoxgloveServerConfig unknown_host;
  unknown_host.endpoint = "not-an-address:8765";
  EXPECT_THROW(FoxgloveServer(unknown_host, two_channels()), Error);
}

}  // namespace
}  // namespace swoop
