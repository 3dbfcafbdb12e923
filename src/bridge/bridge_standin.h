#pragma once
// A stand-in for the flight-side bridge: binds the REQ socket as the original
// bridge does, sends the scripted drone pose at a fixed rate, reads every reply
// (target, "Nothing", "closing") and logs it with its round-trip time. Keeps the
// last known target on "Nothing" and stops on "closing", as the original.

#include <atomic>
#include <cstdint>
#include <fstream>
#include <optional>

#include "bridge/pose_script.h"
#include "core/enum_names.h"
#include "transport/bridge_link.h"

namespace swoop {

// What one exchange got: the names are the reply log's "answer" column.
enum class BridgeAnswer { target, nothing, closing, unanswered, malformed };
inline constexpr EnumNames<BridgeAnswer, 5> kBridgeAnswerNames{{{{BridgeAnswer::target, "target"},
                                                                 {BridgeAnswer::nothing, "nothing"},
                                                                 {BridgeAnswer::closing, "closing"},
                                                                 {BridgeAnswer::unanswered, "unanswered"},
                                                                 {BridgeAnswer::malformed, "malformed"}}},
                                                               "bridge answer"};

struct BridgeConfig {
  PeerEndpoint endpoint{kDefaultBridgeEndpoint, EndpointRole::bind};
  LinkSecurity security = PlainText{};  // CURVE: the vision server's client
  double rate_hz = 30.0;
  Milliseconds reply_timeout{1000};
  std::uint64_t max_requests = 0;  // 0: until "closing" or stopped
  std::string reply_csv;           // one row per exchange
  std::uint64_t print_every = 1;   // a line for every n-th exchange; 0: none
};

struct BridgeCounters {
  std::uint64_t requests = 0, targets = 0, nothings = 0, unanswered = 0, malformed = 0;
  bool closed = false;                     // the vision side said "closing"
  std::optional<BridgeReply> last_target;  // the last known position
};

struct Exchange;

class BridgeStandIn {
 public:
  BridgeStandIn(const BridgeConfig& config, PoseScript script, std::ostream& log);  // throws socket_error
  void run(const std::atomic<bool>& stop);
  const BridgeCounters& counters() const { return counters_; }
  std::string endpoint() const { return client_.endpoint(); }

 private:
  void exchange(double time_s);
  void count(const Exchange& x);
  void print(const Exchange& x) const;
  void write_row(const Exchange& x);

  BridgeConfig config_;
  PoseScript script_;
  std::ostream& log_;
  BridgeClient client_;
  BridgeCounters counters_;
  std::ofstream csv_;
};

}  // namespace swoop
