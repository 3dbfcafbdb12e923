#include "curve/client_allow_list.h"

#include <zmq.h>

#include <array>
#include <atomic>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>
#include <utility>

#include "core/error.h"
#include "curve/curve_certificate.h"
#include "zmq/zmq_socket.h"

namespace swoop {

namespace {

constexpr std::size_t kKeyBytes = 32;
constexpr Milliseconds kStopCheck{100};

std::string key_bytes(const std::string& z85) {
  std::optional<std::string> bytes = curve_key_bytes(z85);
  if (!bytes) throw Error(ErrorCode::invalid_config, "not a Z85 CURVE public key: '" + z85 + "'");
  return *std::move(bytes);
}

std::string z85_of(const std::string& key) {
  if (key.size() != kKeyBytes) return "of " + std::to_string(key.size()) + " bytes (not a CURVE key)";
  std::array<char, 41> text{};
  zmq_z85_encode(text.data(), reinterpret_cast<const std::uint8_t*>(key.data()), key.size());
  return text.data();
}

// The one ZAP handler of the process: a REP socket on the endpoint libzmq asks, answered on its own thread.
class ZapHandler {
 public:
  static ZapHandler& instance() {
    static ZapHandler handler;
    return handler;
  }

  std::string add(std::set<std::string> keys) {
    const std::lock_guard lock(mutex_);
    std::string domain = "swoop-clients-" + std::to_string(next_domain_++);
    lists_[domain].keys = std::move(keys);
    return domain;
  }
  void remove(const std::string& domain) {
    const std::lock_guard lock(mutex_);
    lists_.erase(domain);
  }
  std::vector<std::string> take_refusals(const std::string& domain) {
    const std::lock_guard lock(mutex_);
    const auto list = lists_.find(domain);
    return list == lists_.end() ? std::vector<std::string>{} : std::exchange(list->second.refusals, {});
  }

 private:
  struct List {
    std::set<std::string> keys;
    std::vector<std::string> refusals;
  };

  static SocketOptions handler_options() {
    SocketOptions options;
    options.high_water_mark = 1000;  // every handshake in flight waits here; none may be turned away unheard
    options.heartbeat_interval = Milliseconds(0);
    return options;
  }

  ZapHandler() : socket_(SocketType::rep, handler_options()) {
    socket_.bind("inproc://zeromq.zap.01");
    thread_ = std::thread([this] { serve(); });
  }
  ~ZapHandler() {
    stop_ = true;
    thread_.join();
  }

  void serve() {
    while (!stop_) {
      if (const auto request = socket_.receive(kStopCheck)) socket_.send(answer(*request));
    }
  }

  // RFC 27: version, request id, domain, address, routing id, mechanism, credentials (CURVE: the client's key).
  Multipart answer(const Multipart& request) {
    const std::string id = request.size() > 1 ? request[1] : "";
    const auto reply = [&](const char* code, const std::string& text) {
      return Multipart{"1.0", id, code, text, "", ""};
    };
    if (request.size() < 7 || request[0] != "1.0" || request[5] != "CURVE") {
      return reply("400", "only CURVE clients are admitted");
    }
    const auto known = admits(request[2], request[6]);
    if (!known) return reply("400", "no allow-list for this socket");
    return *known ? reply("200", "OK") : reply("400", "key not allowed");
  }

 public:
  // Nothing for a domain no list owns.
  std::optional<bool> admits(const std::string& domain, const std::string& key) {
    const std::lock_guard lock(mutex_);
    const auto list = lists_.find(domain);
    if (list == lists_.end()) return std::nullopt;
    if (list->second.keys.contains(key)) return true;
    if (list->second.refusals.size() < ClientAllowList::kMaxPendingRefusals) {
      list->second.refusals.push_back("CURVE client " + z85_of(key) + " refused: not among the " +
                                      std::to_string(list->second.keys.size()) + " allowed keys");
    }
    return false;
  }

 private:
  ZmqSocket socket_;
  std::mutex mutex_;
  std::map<std::string, List> lists_;
  int next_domain_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace

ClientAllowList::ClientAllowList(const std::vector<std::string>& public_keys) {
  if (public_keys.empty()) throw Error(ErrorCode::invalid_config, "a CURVE server needs at least one allowed client");
  std::set<std::string> keys;
  for (const std::string& key : public_keys) keys.insert(key_bytes(key));
  size_ = keys.size();
  domain_ = ZapHandler::instance().add(std::move(keys));
}

ClientAllowList::~ClientAllowList() { ZapHandler::instance().remove(domain_); }

bool ClientAllowList::admits(const std::string& client_key) const {
  return ZapHandler::instance().admits(domain_, client_key).value_or(false);
}

std::vector<std::string> ClientAllowList::take_refusals() { return ZapHandler::instance().take_refusals(domain_); }

std::shared_ptr<ClientAllowList> load_client_allow_list(const std::string& dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw Error(ErrorCode::file_not_found, dir + ": no such folder of client certificates");
  std::vector<std::string> keys;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".key") keys.push_back(read_curve_certificate(entry.path().string()).public_key);
  }
  if (keys.empty()) throw Error(ErrorCode::invalid_config, dir + ": no client certificate (NAME.key) in it");
  return std::make_shared<ClientAllowList>(keys);
}

}  // namespace swoop
