// `swoop bridge`: a stand-in for the flight-side bridge, feeding poses and logging replies.

#include <iostream>

#include "app/command_list.h"
#include "app/commands.h"
#include "app/peer_key_options.h"
#include "app/stop_signal.h"
#include "bridge/bridge_standin.h"
#include "core/error.h"

namespace swoop::app {

namespace {

struct BridgeOptions {
  std::string bind = kDefaultBridgeEndpoint, poses_csv, reply_csv;
  std::vector<double> pose_values{0.0, 0.0, 0.85, 0.0, 0.0, 0.0}, path_from, path_to;
  double path_duration_s = 10.0, rate_hz = 30.0, duration_s = 0.0;
  std::uint64_t requests = 0;
  int timeout_ms = 1000;
  std::uint64_t print_every = 1;
  bool loop = false, quiet = false;
  PeerKeyOptions keys;
};

DronePose pose_of(const std::vector<double>& v) { return {{v[0], v[1], v[2]}, {v[3], v[4], v[5]}}; }

PoseScript script_of(const BridgeOptions& o) {
  if (!o.poses_csv.empty()) return PoseScript::from_csv(o.poses_csv);
  if (!o.path_from.empty()) return PoseScript::straight(pose_of(o.path_from), pose_of(o.path_to), o.path_duration_s);
  return PoseScript::fixed(pose_of(o.pose_values));
}

void run_bridge(const BridgeOptions& o) {
  std::atomic<bool>& stop = stop_flag();
  stop_after(o.duration_s);
  PoseScript script = script_of(o);
  script.set_loop(o.loop);
  BridgeConfig config;
  config.endpoint = {o.bind, EndpointRole::bind};
  config.rate_hz = o.rate_hz;
  config.reply_timeout = Milliseconds(o.timeout_ms);
  config.max_requests = o.requests;
  config.reply_csv = o.reply_csv;
  config.print_every = o.quiet ? 0 : o.print_every;
  config.security = o.keys.security();
  BridgeStandIn bridge(config, std::move(script), std::cout);
  std::cout << "bridge: REQ bound on " << bridge.endpoint() << " (" << describe(config.security) << "), " << o.rate_hz
            << " Hz" << std::endl;
  const std::string warning = plain_text_warning("bridge", bridge.endpoint(), config.security,
                                                 "anyone who reaches the port can answer with targets, or \"closing\"");
  if (!warning.empty()) std::cout << "bridge: " << warning << std::endl;
  bridge.run(stop);
}

}  // namespace

void add_bridge_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BridgeOptions>();
  CLI::App* cmd = app.add_subcommand("bridge", std::string(summary_of("bridge")));
  cmd->add_option("--bind", o->bind,
                  "the REQ endpoint the vision server connects to (loopback: the vision server runs on this machine)")
      ->capture_default_str();
  add_peer_key_options(cmd, o->keys);
  auto* fixed = cmd->add_option("--pose-values", o->pose_values, "fixed drone pose x y z roll pitch yaw (m, rad)")
                    ->expected(6)
                    ->capture_default_str();
  auto* csv = cmd->add_option("--poses-csv", o->poses_csv, "poses over time: time_s,x,y,z,roll,pitch,yaw per row");
  auto* from = cmd->add_option("--path-from", o->path_from, "a straight path from this pose ...")->expected(6);
  auto* to = cmd->add_option("--path-to", o->path_to, "... to this one")->expected(6);
  cmd->add_option("--path-duration", o->path_duration_s, "seconds the path takes")->capture_default_str();
  from->needs(to);
  to->needs(from);
  fixed->excludes(csv)->excludes(from);
  csv->excludes(from);
  cmd->add_flag("--loop", o->loop, "repeat the pose script");
  cmd->add_option("--rate", o->rate_hz, "requests per second")->capture_default_str()->check(CLI::Range(0.1, 1000.0));
  cmd->add_option("--timeout-ms", o->timeout_ms, "how long a request waits for its reply")
      ->capture_default_str()
      ->check(CLI::Range(1, 60000));
  cmd->add_option("--requests", o->requests, "stop after this many requests (0: at closing or a signal)");
  cmd->add_option("--duration", o->duration_s, "stop after this many seconds (0: never)");
  cmd->add_option("--csv", o->reply_csv, "write one row per exchange");
  cmd->add_option("--print-every", o->print_every, "a line for every n-th exchange")->capture_default_str();
  cmd->add_flag("--quiet", o->quiet, "no line per reply");
  cmd->callback([o, &exit_code] { exit_code = run_reporting_errors("bridge", [&] { run_bridge(*o); }); });
}

}  // namespace swoop::app
