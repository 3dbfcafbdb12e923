// `swoop vision`: the offboard server between the camera stream and the bridge.

#include <iostream>

#include "app/command_list.h"
#include "app/commands.h"
#include "app/record_profile_option.h"
#include "app/segmenter_options.h"
#include "app/server_key_options.h"
#include "app/stop_signal.h"
#include "core/error.h"
#include "io/json_config.h"
#include "vision/vision_server.h"

namespace swoop::app {

namespace {

struct VisionOptions {
  std::string protocol = "native", endpoint, bridge = kDefaultBridgeEndpoint, intrinsics;
  std::string reply_csv, latency_csv, record, record_profile = "foxglove", view, view_token_file;
  std::vector<std::string> view_origins;
  ConfigOptions config;
  double summary_every_s = 5.0, duration_s = 0.0;
  bool verbose = false, ros2 = false, ros2_compressed = false;
  std::string ros2_camera, ros2_pose;
  int ros2_domain = 0;
};

VisionServerConfig server_config(const VisionOptions& o) {
  const SwoopConfig settings = o.config.load();
  VisionServerConfig c;
  VisionInputs& in = c.inputs;
  in.frames.protocol = parse_or_fail([&] { return kFrameProtocolNames.parse(o.protocol); });
  if (!o.endpoint.empty()) in.frames.endpoint = o.endpoint;
  in.frames.security = frame_link_security(settings.security);
  in.bridge_endpoint = o.bridge;
  in.bridge_security = bridge_link_security(settings.security);
  if (!o.intrinsics.empty()) in.imagezmq_intrinsics = load_intrinsics(o.intrinsics);
  in.ros2_camera = {o.ros2_camera, o.ros2_compressed};
  in.ros2_pose_topic = o.ros2_pose;
  in.ros2_domain = o.ros2_domain;
  c.perception = perception_config(settings);
  c.serving = settings.serving;
  VisionOutputs& out = c.outputs;
  out.reply_csv = o.reply_csv;
  out.latency_csv = o.latency_csv;
  out.observers = {o.record,
                   record_profile_named(o.record_profile),
                   o.view,
                   o.view_origins,
                   o.view_token_file,
                   o.ros2,
                   o.ros2_domain,
                   {c.perception.planner.mounting, c.perception.planner.pose_convention}};
  out.summary_every_s = o.summary_every_s;
  out.print_frames = o.verbose;
  return c;
}

void run_vision(const VisionOptions& o) {
  std::atomic<bool>& stop = stop_flag();
  stop_after(o.duration_s);
  const VisionServerConfig config = server_config(o);
  VisionServer server(config, std::cout);
  const VisionInputs& in = config.inputs;
  std::cout << "vision: frames " << kFrameProtocolNames.name(in.frames.protocol) << " on " << server.frame_endpoint()
            << " (" << describe(in.frames.security) << "), bridge " << in.bridge_endpoint << " ("
            << describe(in.bridge_security) << "), segmenter " << kSegmenterNames.name(config.perception.segmenter.kind)
            << (config.perception.segmenter.detect_then_track ? " (detect-then-track)" : "")
            << (config.perception.target.class_name.empty() ? "" : ", target " + config.perception.target.class_name)
            << ", smoothing " << kSmoothingNames.name(config.serving.smoothing.mode) << ", pose at capture "
            << kPoseAtCaptureNames.name(config.serving.pose_at_capture) << ", max frame age "
            << config.serving.max_frame_age_s * 1000 << " ms" << std::endl;
  if (const std::string engine = server.engine_summary(); !engine.empty()) std::cout << "vision: " << engine << "\n";
  server.run(stop);
  const VisionCounters c = server.counters();
  std::cout << "vision: " << c.frames_received << " frames (" << c.frames_overwritten << " overwritten unread, "
            << c.frames_refused << " refused, " << c.frames_stale << " stale), " << c.poses << " poses: " << c.targets
            << " targets, " << c.repeats << " repeats, " << c.nothings << " nothing" << std::endl;
}

}  // namespace

void add_vision_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<VisionOptions>();
  CLI::App* cmd = app.add_subcommand("vision", std::string(summary_of("vision")));
  cmd->add_option("--protocol", o->protocol, "frame protocol: native, imagezmq or imagezmq_pub")->capture_default_str();
  cmd->add_option("--endpoint", o->endpoint,
                  "frames: where to bind (native, imagezmq) or connect (imagezmq_pub); default "
                  "tcp://127.0.0.1:5555, loopback only: a camera on another machine needs this machine's address");
  cmd->add_option("--bridge", o->bridge, "the bridge's REQ endpoint, connected to")->capture_default_str();
  add_config_options(cmd, o->config, "configuration JSON (swoop config --defaults; config/default.json)");
  cmd->add_option("--intrinsics", o->intrinsics, "camera intrinsics for imagezmq frames (default: the D455)");
  add_setting_option(cmd, o->config, "--curve-key", "vision.security.curve_key");
  add_setting_option(cmd, o->config, "--curve-clients", "vision.security.curve_clients");
  add_setting_switch(cmd, o->config, "--plain-frames", "vision.security.plain_frames");
  add_setting_switch(cmd, o->config, "--plain-bridge", "vision.security.plain_bridge");
  add_segmenter_options(cmd, o->config, "segmenter: geometric, yolox, maskrcnn or yoloseg (default: the config's)");
  add_setting_switch(cmd, o->config, "--detect-then-track", "segmentation.detect_then_track");
  add_setting_option(cmd, o->config, "--max-detection-age-ms", "segmentation.max_detection_age_s",
                     seconds_from_milliseconds, "ms");
  add_setting_option(cmd, o->config, "--smoothing", "vision.smoothing.mode");
  add_setting_option(cmd, o->config, "--pose-at-capture", "vision.pose_at_capture");
  add_setting_option(cmd, o->config, "--max-frame-age-ms", "vision.max_frame_age_s", seconds_from_milliseconds, "ms");
  add_setting_switch(cmd, o->config, "--age-from-receipt", "vision.age_from_receipt");
  cmd->add_option("--reply-csv", o->reply_csv, "write one row per reply");
  cmd->add_option("--latency-csv", o->latency_csv, "write one row of stage timings per planned frame");
  cmd->add_option("--record", o->record,
                  "record every frame planned and its target to this MCAP file (Foxglove, Lichtblick, Rerun; "
                  "replays with swoop camera --source recording:FILE)");
  add_record_profile_option(cmd, o->record_profile);
  cmd->add_flag(
      "--ros2", o->ros2,
      "publish each plan's outcome as ROS 2 topics over Fast DDS (no ROS needed): /swoop/target (what "
      "the bridge was sent), /swoop/estimate (each frame's own), /swoop/detections, /swoop/object_cloud, /tf");
  cmd->add_option("--ros2-camera", o->ros2_camera,
                  "take frames from realsense-ros under this namespace (e.g. /camera/camera: its color/image_raw, "
                  "aligned_depth_to_color/image_raw and color/camera_info) instead of --protocol");
  cmd->add_flag("--ros2-compressed", o->ros2_compressed,
                "with --ros2-camera: image_transport's compressed colour and compressedDepth depth");
  cmd->add_option("--ros2-pose", o->ros2_pose,
                  "take drone poses from this geometry_msgs/PoseStamped topic (e.g. a mocap or PX4 pose), read "
                  "with the configured pose convention");
  cmd->add_option("--ros2-domain", o->ros2_domain,
                  "the DDS domain of every ROS 2 topic (default: ROS_DOMAIN_ID, else 0)")
      ->envname("ROS_DOMAIN_ID")  // ROS 2's own; an unusable value is refused like a flag's
      ->check(CLI::Range(0, 232));
  cmd->add_option("--view", o->view,
                  "serve a live view on HOST:PORT (e.g. 127.0.0.1:8765, port 0: any free one): the Foxglove WebSocket "
                  "protocol for Foxglove and Lichtblick, and a page of its own at http://HOST:PORT/");
  cmd->add_option("--view-origin", o->view_origins,
                  "a web origin whose pages may connect to the live view besides its own page, e.g. "
                  "https://app.foxglove.dev (repeatable); a browser page of any other origin is refused");
  cmd->add_option("--view-token-file", o->view_token_file,
                  "let into the live view only who shows the token in this file (ws://HOST:PORT/?token=..., the "
                  "page as http://HOST:PORT/?token=...); a missing file gets a new random token");
  cmd->add_option("--summary-every", o->summary_every_s, "seconds between latency summaries (0: at the end only)")
      ->capture_default_str();
  cmd->add_option("--duration", o->duration_s, "stop after this many seconds (0: at SIGINT/SIGTERM)");
  cmd->add_flag("--verbose", o->verbose, "one line per reply");
  cmd->callback([o, &exit_code] { exit_code = run_reporting_errors("vision", [&] { run_vision(*o); }); });
}

}  // namespace swoop::app
