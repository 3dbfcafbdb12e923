// `swoop vision`: the offboard server between the camera stream and the bridge.

#include <iostream>

#include "app/commands.h"
#include "app/security_options.h"
#include "app/segmenter_options.h"
#include "app/stop_signal.h"
#include "core/error.h"
#include "grasp/planner_config_json.h"
#include "io/json_config.h"
#include "vision/vision_config.h"
#include "vision/vision_server.h"

namespace swoop::app {

namespace {

struct VisionOptions {
  std::string protocol = "native", endpoint, bridge = kDefaultBridgeEndpoint, config, intrinsics, smoothing;
  std::string pose_at_capture;
  std::string reply_csv, latency_csv;
  SegmenterOptions seg;
  LinkKeys keys;
  double max_frame_age_ms = 0.0, summary_every_s = 5.0, duration_s = 0.0, max_detection_age_ms = 0.0;
  bool age_from_receipt = false, verbose = false, detect_then_track = false;
};

// The configuration file first, then what the command line overrides.
void apply_settings(const VisionOptions& o, VisionServerConfig& c) {
  const VisionSettings file = o.config.empty() ? VisionSettings{} : load_vision_settings(o.config);
  if (!o.config.empty()) c.perception.planner = load_planner_config(o.config);
  SegmenterOptions seg = o.seg;
  if (seg.segmenter.empty()) seg.segmenter = kSegmenterNames.name(file.segmenter);
  c.perception.segmenter = seg.config(file.yolox);
  c.perception.segmenter.detect_then_track = o.detect_then_track || file.detect_then_track;
  c.perception.segmenter.max_detection_age_s =
      o.max_detection_age_ms > 0.0 ? o.max_detection_age_ms / 1000.0 : file.max_detection_age_s;
  c.perception.target = file.target;
  if (!o.seg.target_class.empty()) c.perception.target.class_name = o.seg.target_class;
  if (!o.seg.target_policy.empty()) {
    c.perception.target.policy = parse_or_fail([&] { return target_policy_from_string(o.seg.target_policy); });
  }
  c.smoothing = file.smoothing;
  if (!o.smoothing.empty()) c.smoothing.mode = parse_or_fail([&] { return kSmoothingNames.parse(o.smoothing); });
  c.max_frame_age_s = o.max_frame_age_ms > 0.0 ? o.max_frame_age_ms / 1000.0 : file.max_frame_age_s;
  c.max_capture_lead_s = file.max_capture_lead_s;
  c.workspace = file.workspace;
  const LinkKeys keys = merged(file.security, o.keys);
  c.frames.security = frame_link_security(keys);
  c.bridge_security = bridge_link_security(keys);
  c.pose_at_capture = file.pose_at_capture;
  if (!o.pose_at_capture.empty()) {
    c.pose_at_capture = parse_or_fail([&] { return kPoseAtCaptureNames.parse(o.pose_at_capture); });
  }
}

VisionServerConfig server_config(const VisionOptions& o) {
  VisionServerConfig c;
  c.frames.protocol = parse_or_fail([&] { return kFrameProtocolNames.parse(o.protocol); });
  if (!o.endpoint.empty()) c.frames.endpoint = o.endpoint;
  c.bridge_endpoint = o.bridge;
  if (!o.intrinsics.empty()) c.imagezmq_intrinsics = load_intrinsics(o.intrinsics);
  apply_settings(o, c);
  c.age_from_receipt = o.age_from_receipt;
  c.reply_csv = o.reply_csv;
  c.latency_csv = o.latency_csv;
  c.summary_every_s = o.summary_every_s;
  c.print_frames = o.verbose;
  return c;
}

void run_vision(const VisionOptions& o) {
  std::atomic<bool>& stop = stop_flag();
  stop_after(o.duration_s);
  const VisionServerConfig config = server_config(o);
  VisionServer server(config, std::cout);
  std::cout << "vision: frames " << kFrameProtocolNames.name(config.frames.protocol) << " on "
            << server.frame_endpoint() << " (" << describe(config.frames.security) << "), bridge "
            << config.bridge_endpoint << " (" << describe(config.bridge_security) << "), segmenter "
            << kSegmenterNames.name(config.perception.segmenter.kind)
            << (config.perception.segmenter.detect_then_track ? " (detect-then-track)" : "")
            << (config.perception.target.class_name.empty() ? "" : ", target " + config.perception.target.class_name)
            << ", smoothing " << kSmoothingNames.name(config.smoothing.mode) << ", pose at capture "
            << kPoseAtCaptureNames.name(config.pose_at_capture) << ", max frame age " << config.max_frame_age_s * 1000
            << " ms" << std::endl;
  server.run(stop);
  const VisionCounters c = server.counters();
  std::cout << "vision: " << c.frames_received << " frames (" << c.frames_overwritten << " overwritten unread, "
            << c.frames_refused << " refused, " << c.frames_stale << " stale), " << c.poses << " poses: " << c.targets
            << " targets, " << c.repeats << " repeats, " << c.nothings << " nothing" << std::endl;
}

}  // namespace

void add_vision_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<VisionOptions>();
  CLI::App* cmd = app.add_subcommand("vision", "Serve targets to the bridge from the camera's frames");
  cmd->add_option("--protocol", o->protocol, "frame protocol: native, imagezmq or imagezmq_pub")->capture_default_str();
  cmd->add_option("--endpoint", o->endpoint,
                  "frames: where to bind (native, imagezmq) or connect (imagezmq_pub); default "
                  "tcp://127.0.0.1:5555, loopback only: a camera on another machine needs this machine's address");
  cmd->add_option("--bridge", o->bridge, "the bridge's REQ endpoint, connected to")->capture_default_str();
  cmd->add_option("--config", o->config, "configuration JSON: planner sections and \"vision\" (config/default.json)");
  cmd->add_option("--intrinsics", o->intrinsics, "camera intrinsics for imagezmq frames (default: the D455)");
  add_server_key_options(cmd, o->keys);
  add_plain_link_flags(cmd, o->keys);
  add_segmenter_options(cmd, o->seg, "segmenter: geometric, yolox, maskrcnn or yoloseg (default: the config's)");
  cmd->add_flag("--detect-then-track", o->detect_then_track,
                "yolox: the detector on its own thread, every frame's clusters labelled from its newest detection");
  cmd->add_option("--max-detection-age-ms", o->max_detection_age_ms,
                  "detect-then-track: older detections label nothing (default: the config's)");
  cmd->add_option("--smoothing", o->smoothing, "robust, mean_of_last (the original's) or none");
  cmd->add_option("--pose-at-capture", o->pose_at_capture,
                  "interpolate (wait for the bridge's next pose) or extrapolate (plan at once; default: the config's)");
  cmd->add_option("--max-frame-age-ms", o->max_frame_age_ms, "older frames are never used (default: the config's)");
  cmd->add_flag("--age-from-receipt", o->age_from_receipt,
                "measure frame age from receipt (for a camera whose clock is not synchronised)");
  cmd->add_option("--reply-csv", o->reply_csv, "write one row per reply");
  cmd->add_option("--latency-csv", o->latency_csv, "write one row of stage timings per planned frame");
  cmd->add_option("--summary-every", o->summary_every_s, "seconds between latency summaries (0: at the end only)")
      ->capture_default_str();
  cmd->add_option("--duration", o->duration_s, "stop after this many seconds (0: at SIGINT/SIGTERM)");
  cmd->add_flag("--verbose", o->verbose, "one line per reply");
  cmd->callback([o, &exit_code] { exit_code = run_reporting_errors("vision", [&] { run_vision(*o); }); });
}

}  // namespace swoop::app
