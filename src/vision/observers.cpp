#include "vision/observers.h"

#include "core/host_port.h"
#include "core/topic_names.h"
#include "vision/live_view.h"
#include "vision/ros2_outputs.h"
#include "vision/run_recorder.h"
#include "vision/view_token.h"

namespace swoop {

namespace {

std::unique_ptr<PlanObserver> open_view(const ObserverConfig& config, ServerLog& log) {
  LiveViewConfig v;
  v.server.endpoint = config.view_endpoint;
  v.server.allowed_origins = config.view_origins;
  const ViewToken token =
      config.view_token_file.empty() ? ViewToken{} : load_or_make_view_token(config.view_token_file);
  v.server.token = token.token;
  v.server.name = "swoop vision";
  v.server.log = [&log](const std::string& line) { log.say(line, "\n"); };
  v.view = config.view;
  auto opened = std::make_unique<LiveView>(std::move(v));
  // The port as bound: 0 in the endpoint picks a free one (the server has read the endpoint already).
  const std::string host = parse_host_port(config.view_endpoint)->host;
  const std::string at = HostPort{host, opened->port()}.text();
  const std::string query = token.token.empty() ? "" : "?token=" + token.token;
  log.say("vision: live view on ws://", at, "/", query, " (Foxglove WebSocket) and its page at http://", at, "/", query,
          "\n");
  if (!token.token.empty()) {
    log.say("vision: the live view lets in only who shows its token (", token.made ? "new, written to " : "from ",
            config.view_token_file, ")\n");
  } else if (!is_loopback_host(host)) {
    log.say("WARNING: the live view listens beyond this machine (", at,
            ") without a token: anyone who reaches the port sees the camera and the plans; bind it to 127.0.0.1 and "
            "tunnel to it (ssh -L), or give it a token (--view-token-file), unless the network is yours alone\n");
  }
  return opened;
}

std::unique_ptr<PlanObserver> open_ros2(const ObserverConfig& config, ServerLog& log) {
  Ros2OutputsConfig r;
  r.node.domain_id = config.ros2_domain;
  r.node.name = "swoop_vision";
  r.view = config.view;
  const std::string discovery = ros2::describe(r.node.discovery);
  auto opened = std::make_unique<Ros2Outputs>(std::move(r));
  log.say("vision: ROS 2 topics ", kRos2TargetTopic, ", ", kRos2DetectionsTopic, ", ", kRos2ObjectCloudTopic, " and ",
          kTfTopic, " on DDS domain ", config.ros2_domain, " (Fast DDS; ", discovery, ")\n");
  if (opened->publishes_mounting())
    log.say("vision: ROS 2: the mounting, body -> camera, latched on ", kTfStaticTopic, "\n");
  return opened;
}

}  // namespace

std::vector<std::unique_ptr<PlanObserver>> open_observers(const ObserverConfig& config, ServerLog& log) {
  std::vector<std::unique_ptr<PlanObserver>> out;
  if (!config.record_mcap.empty())
    out.push_back(std::make_unique<RunRecorder>(config.record_mcap, config.view, config.record_profile));
  if (!config.view_endpoint.empty()) out.push_back(open_view(config, log));
  if (config.ros2) out.push_back(open_ros2(config, log));
  return out;
}

bool observers_keep_payloads(const ObserverConfig& config) {
  return !config.record_mcap.empty() || !config.view_endpoint.empty();
}

}  // namespace swoop
