#include "foxglove/foxglove_server.h"

#include <array>
#include <atomic>
// clang-format off
#include <utility>  // before Asio: Boost 1.74's awaitable.hpp uses std::exchange without it
#include <boost/asio.hpp>
// clang-format on
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <deque>
#include <list>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "core/error.h"
#include "core/host_port.h"

namespace swoop {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using Payload = FoxgloveServer::Payload;
using Clock = std::chrono::steady_clock;

namespace {

constexpr std::size_t kMaxHttpHeaderBytes = 8 * 1024;
// Messages handed over but not yet queued: the server's thread drains them at once, so this is reached
// only when it is starved; then publish() drops rather than let memory grow.
constexpr int kMaxPendingPublishes = 256;
// Replies to a viewer's requests (status, advertise) are never dropped; a viewer that keeps asking
// without reading them is closed when this many wait.
constexpr std::size_t kMaxQueuedReplies = 64;

std::chrono::milliseconds duration_of(double seconds) {
  return std::chrono::milliseconds(static_cast<std::int64_t>(seconds * 1000.0));
}

std::pair<std::string, std::uint16_t> parse_endpoint(const std::string& endpoint) {
  const std::optional<HostPort> at = parse_host_port(endpoint);
  if (!at) {
    throw Error(ErrorCode::invalid_argument,
                "view endpoint '" + endpoint + "': expected host:port, e.g. " + std::string(kDefaultViewEndpoint));
  }
  return {at->host, static_cast<std::uint16_t>(at->port)};
}

struct Outgoing {
  bool text = true;
  bool droppable = false;  // message data; replies to requests are not
  std::string head;
  std::shared_ptr<const Payload> body;
};

class Viewer;

// A connection before it is a viewer, its HTTP request or WebSocket handshake in progress. When every handshake slot
// is taken, the oldest is dropped for a newcomer: slow handshakes cannot keep a viewer out, they only churn.
class Handshake {
 public:
  virtual void drop() = 0;

 protected:
  ~Handshake() = default;
};

// What a connection needs of its server; the server's Impl implements it, so connections see nothing else of it.
// Every call comes on the server's thread.
class ConnectionHost {
 public:
  virtual const FoxgloveServerConfig& config() const = 0;
  virtual std::size_t channel_count() const = 0;
  virtual void say(const std::string& line) const = 0;
  // The first line of its kind only: a refusal a peer can repeat at will is counted, not said each time.
  virtual void say_once(const std::string& kind, const std::string& line) = 0;
  virtual void count(void (*change)(FoxgloveServerCounters&)) = 0;
  virtual const std::vector<std::string>& greeting() const = 0;  // serverInfo, then advertise
  virtual void subscribers_changed(ChannelId channel, int change) = 0;
  virtual void handshake_started(Handshake* handshake) = 0;
  virtual void handshake_ended(Handshake* handshake) = 0;  // also for one dropped
  // Whether one more viewer may join: there is a slot, or the idlest viewer that subscribes to nothing gave its up.
  virtual bool make_room_for_viewer() = 0;
  virtual void viewer_opened(const std::shared_ptr<Viewer>& viewer) = 0;
  virtual void viewer_closed(const std::shared_ptr<Viewer>& viewer) = 0;

 protected:
  ~ConnectionHost() = default;
};

}  // namespace

struct FoxgloveServer::Impl final : ConnectionHost {
  FoxgloveServerConfig settings;
  std::vector<FoxgloveChannel> channels;
  asio::io_context io;
  tcp::acceptor acceptor{io};
  std::set<std::shared_ptr<Viewer>> viewers;  // the server's thread only
  std::list<Handshake*> handshakes;           // the server's thread only, oldest first; each removes itself
  std::unique_ptr<std::atomic<int>[]> subscribers;
  std::atomic<int> pending_publishes{0};
  std::uint16_t port = 0;
  mutable std::mutex counters_mutex;
  FoxgloveServerCounters counters;
  std::set<std::string> said_once;  // the server's thread only
  std::thread thread;

  const FoxgloveServerConfig& config() const override { return settings; }
  std::size_t channel_count() const override { return channels.size(); }
  void say(const std::string& line) const override {
    if (settings.log) settings.log(line);
  }
  void say_once(const std::string& kind, const std::string& line) override {
    if (said_once.insert(kind).second) say(line);
  }
  void count(void (*change)(FoxgloveServerCounters&)) override {
    std::lock_guard lock(counters_mutex);
    change(counters);
  }
  std::vector<std::string> greeting_messages;  // the same for every viewer: the channels never change
  const std::vector<std::string>& greeting() const override { return greeting_messages; }
  void subscribers_changed(ChannelId channel, int change) override { subscribers[channel] += change; }
  void handshake_started(Handshake* handshake) override { handshakes.push_back(handshake); }
  void handshake_ended(Handshake* handshake) override { handshakes.remove(handshake); }
  bool make_room_for_viewer() override;
  void viewer_opened(const std::shared_ptr<Viewer>& viewer) override;
  void viewer_closed(const std::shared_ptr<Viewer>& viewer) override;
  void drop_oldest_handshake();
  void accept_next();
  void publish(ChannelId channel, std::uint64_t timestamp_ns, const std::shared_ptr<const Payload>& payload);
};

namespace {

// One WebSocket connection after the handshake: its subscriptions, its queue of messages to write.
class Viewer final : public std::enable_shared_from_this<Viewer>, public Handshake {
 public:
  Viewer(ConnectionHost& server, tcp::socket socket, std::string peer)
      : server_(server), ws_(std::move(socket)), peer_(std::move(peer)) {}

  void accept(http::request<http::string_body> request) {
    websocket::stream_base::timeout timeout{};
    timeout.handshake_timeout = duration_of(server_.config().handshake_timeout_s);
    timeout.idle_timeout = duration_of(server_.config().idle_timeout_s);
    timeout.keep_alive_pings = true;
    ws_.set_option(timeout);
    ws_.read_message_max(server_.config().max_request_bytes);
    ws_.set_option(websocket::stream_base::decorator([](websocket::response_type& response) {
      response.set(http::field::sec_websocket_protocol, kFoxgloveSubprotocol);
      response.set(http::field::server, "swoop");
    }));
    server_.handshake_started(this);
    ws_.async_accept(request, [self = shared_from_this()](beast::error_code ec) { self->on_accept(ec); });
  }

  void drop() override { close_now(); }
  bool subscribes_nothing() const { return subscriptions_.size() == 0; }
  Clock::time_point last_heard() const { return last_heard_; }
  // Gives its slot to a newcomer at once.
  void make_way() {
    server_.say_once(
        "made way", "view: viewer " + peer_ +
                        " (subscribed to nothing, the idlest) closed to admit a new one; more such closes are counted");
    finish();
  }

  void send_data(ChannelId channel, std::uint64_t timestamp_ns, const std::shared_ptr<const Payload>& payload) {
    if (const auto id = subscriptions_.id_of(channel))
      enqueue({false, true, message_data_head(*id, timestamp_ns), payload});
  }

  void close_now() {
    beast::error_code ignored;
    beast::get_lowest_layer(ws_).socket().close(ignored);
  }

 private:
  void on_accept(beast::error_code ec) {
    server_.handshake_ended(this);
    last_heard_ = Clock::now();
    if (ec) {
      server_.count([](auto& c) { ++c.connections_refused; });
      server_.say_once("handshake", "view: WebSocket handshake with " + peer_ + " failed: " + ec.message() +
                                        "; more such failures are counted, not said");
      return finish();
    }
    server_.viewer_opened(shared_from_this());
    server_.say("view: viewer " + peer_ + " connected");
    for (const std::string& message : server_.greeting()) reply(message);
    read_next();
  }

  void read_next() {
    ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

  void on_read(beast::error_code ec) {
    if (ec) {
      server_.say("view: viewer " + peer_ + " gone (" + ec.message() + ")");
      return finish();
    }
    last_heard_ = Clock::now();
    if (ws_.got_text()) {
      handle(beast::buffers_to_string(in_.data()));
    } else {
      refuse("binary messages are not accepted: this server advertises no clientPublish");
    }
    in_.consume(in_.size());
    read_next();
  }

  // One status for a request however many of its parts are refused: a request of thousands of bad parts costs one
  // answer and one count, never one each.
  void handle(const std::string& text) {
    const std::vector<std::string> refused = subscriptions_.apply(text, changed());
    if (refused.empty()) return;
    const std::string more =
        refused.size() > 1 ? " (and " + std::to_string(refused.size() - 1) + " more refused in this request)" : "";
    refuse(refused.front() + more);
  }

  FoxgloveSubscriptions::OnChange changed() {
    return [this](ChannelId channel, int change) { server_.subscribers_changed(channel, change); };
  }

  void refuse(const std::string& why) {
    server_.count([](auto& c) { ++c.requests_refused; });
    reply(error_status_message(why));
  }

  void reply(std::string text) { enqueue({true, false, std::move(text), nullptr}); }

  void enqueue(Outgoing message) {
    if (closed_ || closing_) return;
    if (message.droppable && drop_oldest_data_if_full()) server_.count([](auto& c) { ++c.messages_dropped; });
    if (!message.droppable && ++replies_queued_ > kMaxQueuedReplies) {
      server_.say("view: viewer " + peer_ + " sends requests faster than it reads the answers: closed");
      closing_ = true;  // said once: the read side finishes the viewer
      return close_now();
    }
    queue_.push_back(std::move(message));
    if (!writing_) write_next();
  }

  // The message being written (the front, while writing) stays.
  bool drop_oldest_data_if_full() {
    const auto data = std::count_if(queue_.begin(), queue_.end(), [](const Outgoing& m) { return m.droppable; });
    if (static_cast<std::size_t>(data) < server_.config().queue_messages) return false;
    const auto oldest =
        std::find_if(queue_.begin() + (writing_ ? 1 : 0), queue_.end(), [](const Outgoing& m) { return m.droppable; });
    if (oldest == queue_.end()) return false;
    queue_.erase(oldest);
    return true;
  }

  void write_next() {
    writing_ = true;
    const Outgoing& m = queue_.front();
    ws_.text(m.text);
    std::array<asio::const_buffer, 2> buffers{asio::buffer(m.head),
                                              m.body ? asio::buffer(*m.body) : asio::const_buffer()};
    ws_.async_write(buffers, [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_write(ec); });
  }

  void on_write(beast::error_code ec) {
    const Outgoing& m = queue_.front();
    if (m.droppable) {
      server_.count([](auto& c) { ++c.messages_sent; });
    } else {
      --replies_queued_;
    }
    queue_.pop_front();
    writing_ = false;
    if (ec || closed_) {
      queue_.clear();
      return finish();  // the read side says why
    }
    if (!queue_.empty()) write_next();
  }

  // The message being written stays queued until its write returns: Beast reads its bytes until then.
  void finish() {
    queue_.erase(queue_.begin() + (writing_ ? 1 : 0), queue_.end());
    if (closed_) return;
    closed_ = true;
    subscriptions_.clear(changed());
    close_now();
    server_.viewer_closed(shared_from_this());
  }

  ConnectionHost& server_;
  websocket::stream<beast::tcp_stream> ws_;
  std::string peer_;
  beast::flat_buffer in_;
  FoxgloveSubscriptions subscriptions_{server_.channel_count()};
  std::deque<Outgoing> queue_;
  std::size_t replies_queued_ = 0;
  bool writing_ = false, closed_ = false, closing_ = false;
  Clock::time_point last_heard_;
};

// A connection before it is a viewer: one HTTP request, the page, a refusal, or the WebSocket upgrade.
class HttpRequest final : public std::enable_shared_from_this<HttpRequest>, public Handshake {
 public:
  HttpRequest(ConnectionHost& server, tcp::socket socket, std::string peer)
      : server_(server), stream_(std::move(socket)), peer_(std::move(peer)) {}

  void drop() override {
    beast::error_code ignored;
    stream_.socket().close(ignored);
  }

  void read() {
    server_.handshake_started(this);
    parser_.header_limit(kMaxHttpHeaderBytes);
    parser_.body_limit(0);
    stream_.expires_after(duration_of(server_.config().handshake_timeout_s));
    http::async_read(stream_, buffer_, parser_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

 private:
  void on_read(beast::error_code ec) {
    if (ec) {
      server_.count([](auto& c) { ++c.connections_refused; });
      server_.say_once("http", "view: no usable HTTP request from " + peer_ + " (" + ec.message() +
                                   "); more such connections are counted, not said");
      return done();
    }
    http::request<http::string_body> request = parser_.release();
    if (websocket::is_upgrade(request)) return upgrade(std::move(request));
    const std::string target(request.target());
    const std::string_view path = target_path(target);
    if (request.method() == http::verb::get && path == "/" && !server_.config().page_html.empty()) {
      server_.count([](auto& c) { ++c.pages_served; });
      return respond(http::status::ok, "text/html; charset=utf-8", server_.config().page_html);
    }
    // A browser asks for the page's icon on every load: none, and no error in its console.
    if (request.method() == http::verb::get && path == "/favicon.ico") {
      return respond(http::status::no_content, "image/x-icon", "");
    }
    respond(http::status::not_found, "text/plain", "not found\n");
  }

  // A foreign page, another subprotocol, or every viewer slot held by a subscriber: refused with an HTTP status;
  // else the connection becomes a viewer.
  void upgrade(http::request<http::string_body> request) {
    const std::string origin(request[http::field::origin]);
    if (!origin_may_connect(origin, std::string(request[http::field::host]), server_.config().allowed_origins)) {
      server_.say_once("origin", "view: refused a viewer from the page of " + origin +
                                     " (not this server's own, nor allowed); more such refusals are counted, not said");
      return refuse(http::status::forbidden, "a page of another origin may not read this view\n");
    }
    if (!carries_view_token(std::string(request.target()), server_.config().token)) {
      server_.say_once("token", "view: refused a viewer from " + peer_ +
                                    " without the view's token; more such refusals are counted, not said");
      return refuse(http::status::unauthorized, "this view needs its token: ws://HOST:PORT/?token=...\n");
    }
    if (!offers_foxglove_subprotocol(std::string(request[http::field::sec_websocket_protocol]))) {
      return refuse(http::status::bad_request,
                    std::string("a WebSocket here speaks the subprotocol ") + kFoxgloveSubprotocol + " only\n");
    }
    if (!server_.make_room_for_viewer()) {
      server_.say_once("slots",
                       "view: refused a viewer from " + peer_ +
                           ": every viewer slot is held by a viewer that subscribes; more such refusals are counted");
      return refuse(http::status::service_unavailable, "every viewer slot is taken\n");
    }
    stream_.expires_never();
    server_.handshake_ended(this);
    std::make_shared<Viewer>(server_, stream_.release_socket(), peer_)->accept(std::move(request));
  }

  void refuse(http::status status, std::string why) {
    server_.count([](auto& c) { ++c.connections_refused; });
    respond(status, "text/plain", std::move(why));
  }

  void respond(http::status status, const char* type, std::string body) {
    auto response = std::make_shared<http::response<http::string_body>>(status, 11);
    response->set(http::field::server, "swoop");
    response->set(http::field::content_type, type);
    response->set(http::field::cache_control, "no-store");
    response->keep_alive(false);
    response->body() = std::move(body);
    response->prepare_payload();
    http::async_write(stream_, *response,
                      [self = shared_from_this(), response](beast::error_code, std::size_t) { self->done(); });
  }

  void done() {
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_both, ignored);
    stream_.close();
    server_.handshake_ended(this);
  }

  ConnectionHost& server_;
  beast::tcp_stream stream_;
  std::string peer_;
  beast::flat_buffer buffer_;
  http::request_parser<http::string_body> parser_;
};

std::string peer_of(const tcp::socket& socket) {
  beast::error_code ec;
  const auto remote = socket.remote_endpoint(ec);
  return ec ? std::string("an unknown peer") : remote.address().to_string() + ":" + std::to_string(remote.port());
}

}  // namespace

void FoxgloveServer::Impl::viewer_opened(const std::shared_ptr<Viewer>& viewer) {
  viewers.insert(viewer);
  count([](auto& c) {
    ++c.viewers_connected;
    ++c.viewers_now;
  });
}

bool FoxgloveServer::Impl::make_room_for_viewer() {
  if (viewers.size() < settings.max_viewers) return true;
  Viewer* idlest = nullptr;
  for (const auto& v : viewers) {
    if (v->subscribes_nothing() && (!idlest || v->last_heard() < idlest->last_heard())) idlest = v.get();
  }
  if (idlest == nullptr) return false;
  count([](auto& c) { ++c.connections_refused; });
  idlest->make_way();
  return true;
}

void FoxgloveServer::Impl::drop_oldest_handshake() {
  Handshake* oldest = handshakes.front();
  handshakes.pop_front();
  count([](auto& c) { ++c.connections_refused; });
  say_once("handshakes", "view: a connection still in its handshake closed to admit a newer one (" +
                             std::to_string(settings.max_handshakes) + " at most); more such closes are counted");
  oldest->drop();
}

void FoxgloveServer::Impl::viewer_closed(const std::shared_ptr<Viewer>& viewer) {
  if (viewers.erase(viewer) > 0) count([](auto& c) { --c.viewers_now; });
}

void FoxgloveServer::Impl::accept_next() {
  acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
    if (ec == asio::error::operation_aborted) return;
    if (!ec) {
      if (handshakes.size() >= settings.max_handshakes) drop_oldest_handshake();
      const std::string peer = peer_of(socket);
      std::make_shared<HttpRequest>(*this, std::move(socket), peer)->read();
    }
    accept_next();
  });
}

void FoxgloveServer::Impl::publish(ChannelId channel, std::uint64_t timestamp_ns,
                                   const std::shared_ptr<const Payload>& payload) {
  for (const auto& viewer : viewers) viewer->send_data(channel, timestamp_ns, payload);
}

FoxgloveServer::FoxgloveServer(FoxgloveServerConfig config, std::vector<FoxgloveChannel> channels)
    : impl_(std::make_unique<Impl>()) {
  if (!config.token.empty()) check_view_token(config.token);
  impl_->settings = std::move(config);
  impl_->channels = std::move(channels);
  impl_->subscribers = std::make_unique<std::atomic<int>[]>(impl_->channels.size());
  // The session id names this server's run: a viewer that sees it change knows the server restarted.
  const auto session = std::to_string(std::chrono::system_clock::now().time_since_epoch().count());
  impl_->greeting_messages = {server_info_message(impl_->settings.name, session), advertise_message(impl_->channels)};
  const auto [host, port] = parse_endpoint(impl_->settings.endpoint);
  try {
    const tcp::endpoint at(asio::ip::make_address(host), port);
    impl_->acceptor.open(at.protocol());
    impl_->acceptor.set_option(asio::socket_base::reuse_address(true));
    impl_->acceptor.bind(at);
    impl_->acceptor.listen();
    impl_->port = impl_->acceptor.local_endpoint().port();
  } catch (const boost::system::system_error& e) {
    throw Error(ErrorCode::socket_error, "view endpoint " + impl_->settings.endpoint + ": " + e.code().message());
  }
  impl_->accept_next();
  impl_->thread = std::thread([impl = impl_.get()] { impl->io.run(); });
}

// The connections close as the io_context goes, with the handlers that hold them.
FoxgloveServer::~FoxgloveServer() {
  impl_->io.stop();
  impl_->thread.join();
}

std::uint16_t FoxgloveServer::port() const { return impl_->port; }

bool FoxgloveServer::has_subscribers(ChannelId channel) const {
  return channel < impl_->channels.size() && impl_->subscribers[channel].load() > 0;
}

void FoxgloveServer::publish(ChannelId channel, std::uint64_t timestamp_ns, Payload payload) {
  if (!has_subscribers(channel)) return;
  if (impl_->pending_publishes.fetch_add(1) >= kMaxPendingPublishes) {
    impl_->pending_publishes.fetch_sub(1);
    impl_->count([](auto& c) { ++c.messages_dropped; });
    return;
  }
  auto shared = std::make_shared<const Payload>(std::move(payload));
  asio::post(impl_->io, [impl = impl_.get(), channel, timestamp_ns, shared] {
    impl->pending_publishes.fetch_sub(1);
    impl->publish(channel, timestamp_ns, shared);
  });
}

FoxgloveServerCounters FoxgloveServer::counters() const {
  std::lock_guard lock(impl_->counters_mutex);
  return impl_->counters;
}

}  // namespace swoop
