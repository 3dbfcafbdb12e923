// `swoop record`: receive a native stream as the vision server would and keep it in one file.

#include <iostream>

#include "app/command_list.h"
#include "app/commands.h"
#include "app/security_options.h"
#include "app/stop_signal.h"
#include "core/error.h"
#include "transport/frame_link.h"
#include "transport/frame_recording.h"

namespace swoop::app {

namespace {

struct RecordOptions {
  std::string endpoint = kDefaultFrameEndpoint, output;
  LinkKeys keys;
  std::uint64_t frames = 0;
  double duration_s = 0.0;
};

void run_record(const RecordOptions& o) {
  std::atomic<bool>& stop = stop_flag();
  stop_after(o.duration_s);
  FrameLinkConfig link;
  link.endpoint = o.endpoint;
  link.keep_payloads = true;
  link.security = frame_link_security(checked(o.keys));
  auto receiver = make_frame_receiver(link, {});
  FrameRecordingWriter writer(o.output);
  std::cerr << "record: native frames on " << receiver->endpoint() << " -> " << o.output << std::endl;
  while (!stop && (o.frames == 0 || writer.frames_written() < o.frames)) {
    try {
      if (auto frame = receiver->receive(Milliseconds(50))) writer.write(frame->payloads);
    } catch (const Error& e) {
      if (e.code() == ErrorCode::unreadable_file) throw;
      std::cerr << "record: refused a frame (" << kErrorCodeNames.name(e.code()) << "): " << e.what() << std::endl;
    }
  }
  std::cerr << "record: " << writer.frames_written() << " frames written" << std::endl;
}

}  // namespace

void add_record_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<RecordOptions>();
  CLI::App* cmd = app.add_subcommand("record", std::string(summary_of("record")));
  cmd->add_option("--endpoint", o->endpoint, "where to bind for the camera (loopback unless an address is given)")
      ->capture_default_str();
  add_server_key_options(cmd, o->keys);
  cmd->add_option("--output,-o", o->output, "the recording file")->required();
  cmd->add_option("--frames", o->frames, "stop after this many frames (0: at SIGINT/SIGTERM)");
  cmd->add_option("--duration", o->duration_s, "stop after this many seconds (0: never)");
  cmd->callback([o, &exit_code] { exit_code = run_reporting_errors("record", [&] { run_record(*o); }); });
}

}  // namespace swoop::app
