// `swoop camera`: the onboard publisher, streaming frames from a source to the vision server.

#include <iostream>

#include "app/command_list.h"
#include "app/commands.h"
#include "app/peer_key_options.h"
#include "app/stop_signal.h"
#include "camera/camera_publisher.h"
#include "core/error.h"
#include "sources/open_frame_source.h"

namespace swoop::app {

namespace {

struct CameraOptions {
  std::string source = "synthetic", protocol = "native", endpoint, depth_codec = "rvl_zstd", name = "swoop-camera";
  double fps = 15.0, duration_s = 0.0;
  std::uint64_t frames = 0;
  int jpeg_quality = 95, timeout_ms = 1000;
  bool once = false, recorded_rate = false, verbose = false;
  PeerKeyOptions keys;
};

CameraConfig camera_config(const CameraOptions& o) {
  CameraConfig c;
  c.link.protocol = parse_or_fail([&] { return kFrameProtocolNames.parse(o.protocol); });
  c.link.encoding.depth_codec = parse_or_fail([&] { return kDepthCodecNames.parse(o.depth_codec); });
  if (!o.endpoint.empty()) c.link.endpoint = o.endpoint;
  c.link.security = o.keys.security();
  c.link.encoding.jpeg_quality = o.jpeg_quality;
  c.link.reply_timeout = Milliseconds(o.timeout_ms);
  c.link.sender_name = o.name;
  c.fps = o.fps;
  c.max_frames = o.frames;
  c.loop = !o.once;
  c.recorded_rate = o.recorded_rate;
  c.print_frames = o.verbose;
  return c;
}

void run_camera(const CameraOptions& o) {
  std::atomic<bool>& stop = stop_flag();
  stop_after(o.duration_s);
  const CameraConfig config = camera_config(o);
  CameraPublisher camera(config, std::cerr);
  std::cerr << "camera: " << o.source << " -> " << kFrameProtocolNames.name(config.link.protocol) << " "
            << config.link.endpoint << " (" << describe(config.link.security) << ") ";
  if (o.recorded_rate) {
    std::cerr << "at the recording's own rate" << std::endl;
  } else {
    std::cerr << "at " << o.fps << " fps" << std::endl;
  }
  const std::string warning = plain_text_warning("frame", config.link.endpoint, config.link.security,
                                                 "anyone on the way can read the frames, and any listener take them");
  if (!warning.empty()) std::cerr << "camera: " << warning << std::endl;
  camera.run(*open_frame_source(o.source), stop);
  const CameraCounters& c = camera.counters();
  std::cerr << "camera: " << c.sent << " sent, " << c.delivered << " delivered, " << c.refused << " refused, "
            << c.unanswered << " unanswered, " << c.skipped_ticks << " ticks skipped" << std::endl;
}

}  // namespace

void add_camera_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<CameraOptions>();
  CLI::App* cmd = app.add_subcommand("camera", std::string(summary_of("camera")));
  cmd->add_option("--source", o->source,
                  "synthetic, folder:DIR (NAME_color.png + NAME_depth.png [+ intrinsics.json]), data[:DIR] "
                  "(../shared/data), or recording:FILE (from swoop record)")
      ->capture_default_str();
  cmd->add_option("--protocol", o->protocol, "native, imagezmq (the original's REQ/REP) or imagezmq_pub")
      ->capture_default_str();
  cmd->add_option("--endpoint", o->endpoint,
                  "where to connect (native, imagezmq) or bind (imagezmq_pub); default tcp://127.0.0.1:5555 "
                  "(a PUB for a vision server on another machine binds this machine's address, or tcp://*:5555)");
  cmd->add_option("--fps", o->fps, "frame rate; 0: as fast as the receiver answers")->capture_default_str();
  cmd->add_option("--frames", o->frames, "stop after sending this many frames (0: never)");
  cmd->add_option("--duration", o->duration_s, "stop after this many seconds (0: never)");
  cmd->add_flag("--once", o->once, "send the source once instead of looping over it");
  cmd->add_flag("--recorded-rate", o->recorded_rate, "replay a recording at its recorded rate instead of --fps");
  cmd->add_option("--depth-codec", o->depth_codec, "native depth codec: rvl_zstd, rvl or png")->capture_default_str();
  cmd->add_option("--jpeg-quality", o->jpeg_quality, "colour JPEG quality (every protocol; the original's is 95)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  cmd->add_option("--timeout-ms", o->timeout_ms, "how long a frame waits for the receiver's answer")
      ->capture_default_str()
      ->check(CLI::Range(1, 60000));
  cmd->add_option("--name", o->name, "imagezmq sender name (the original used the host name)")->capture_default_str();
  cmd->add_flag("--verbose", o->verbose, "one line per delivered frame");
  add_peer_key_options(cmd, o->keys);
  cmd->callback([o, &exit_code] { exit_code = run_reporting_errors("camera", [&] { run_camera(*o); }); });
}

}  // namespace swoop::app
