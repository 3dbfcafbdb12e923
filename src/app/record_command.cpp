// `swoop record`: receive a native stream as the vision server would and keep it in one file.

#include <iostream>
#include <optional>

#include "app/command_list.h"
#include "app/commands.h"
#include "app/record_profile_option.h"
#include "app/server_key_options.h"
#include "app/stop_signal.h"
#include "core/error.h"
#include "recording/frame_mcap.h"
#include "recording/frame_recording.h"
#include "transport/frame_link.h"

namespace swoop::app {

namespace {

struct RecordOptions {
  std::string endpoint = kDefaultFrameEndpoint, output, mcap, mcap_profile = "foxglove";
  LinkKeys keys;
  std::uint64_t frames = 0;
  double duration_s = 0.0;
};

// The files a frame goes to: the native recording, the MCAP one, or both.
class Recorders {
 public:
  explicit Recorders(const RecordOptions& o) {
    if (o.output.empty() && o.mcap.empty()) throw Error(ErrorCode::invalid_argument, "record: give --output or --mcap");
    if (!o.output.empty()) native_.emplace(o.output);
    if (!o.mcap.empty()) mcap_.emplace(o.mcap, record_profile_named(o.mcap_profile));
  }
  void write(const ReceivedFrame& f) {
    if (native_) native_->write(f.payloads);
    if (mcap_) mcap_->write(f.payloads, f.frame, f.received.wall_ns);
    ++frames_;
  }
  void close() {
    if (mcap_) mcap_->close();
  }
  std::size_t frames_written() const { return frames_; }

 private:
  std::optional<FrameRecordingWriter> native_;
  std::optional<FrameMcapWriter> mcap_;
  std::size_t frames_ = 0;
};

void run_record(const RecordOptions& o) {
  std::atomic<bool>& stop = stop_flag();
  stop_after(o.duration_s);
  FrameLinkConfig link;
  link.endpoint = o.endpoint;
  link.keep_payloads = true;
  link.security = frame_link_security(checked(o.keys));
  auto receiver = make_frame_receiver(link, {});
  Recorders writer(o);
  std::cerr << "record: native frames on " << receiver->endpoint() << " ->" << (o.output.empty() ? "" : " " + o.output)
            << (o.mcap.empty() ? "" : " " + o.mcap + " (MCAP)") << std::endl;
  while (!stop && (o.frames == 0 || writer.frames_written() < o.frames)) {
    try {
      if (auto frame = receiver->receive(Milliseconds(50))) writer.write(*frame);
    } catch (const Error& e) {
      if (e.code() == ErrorCode::unreadable_file) throw;
      std::cerr << "record: refused a frame (" << kErrorCodeNames.name(e.code()) << "): " << e.what() << std::endl;
    }
  }
  writer.close();
  std::cerr << "record: " << writer.frames_written() << " frames written" << std::endl;
}

}  // namespace

void add_record_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<RecordOptions>();
  CLI::App* cmd = app.add_subcommand("record", std::string(summary_of("record")));
  cmd->add_option("--endpoint", o->endpoint, "where to bind for the camera (loopback unless an address is given)")
      ->capture_default_str();
  add_server_key_options(cmd, o->keys);
  cmd->add_option("--output,-o", o->output, "the recording file (swoop's own format)");
  cmd->add_option("--mcap", o->mcap,
                  "also or instead an MCAP file: colour as foxglove.CompressedImage, depth as foxglove.RawImage, "
                  "and the native frames for replay (opens in Foxglove, Lichtblick, Rerun)");
  add_record_profile_option(cmd, o->mcap_profile);
  cmd->add_option("--frames", o->frames, "stop after this many frames (0: at SIGINT/SIGTERM)");
  cmd->add_option("--duration", o->duration_s, "stop after this many seconds (0: never)");
  cmd->callback([o, &exit_code] { exit_code = run_reporting_errors("record", [&] { run_record(*o); }); });
}

}  // namespace swoop::app
