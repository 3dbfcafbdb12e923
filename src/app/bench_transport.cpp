// `swoop bench --transport`: per frame pair, encode + transit + decode over
// loopback TCP with real ZeroMQ sockets: the native protocol (one multipart
// message, RVL + zstd depth) against the imagezmq way (two REQ round trips,
// PNG level 2 depth), and the native protocol over CurveZMQ against plain
// text (the price of encryption), in one run, as ratios.

#include <fstream>
#include <iomanip>
#include <iostream>
#include <thread>

#include "app/bench_support.h"
#include "core/clock.h"
#include "core/error.h"
#include "curve/link_security.h"
#include "sources/open_frame_source.h"
#include "transport/frame_link.h"

namespace swoop::app {

namespace {

// Milliseconds per pair from the start of encoding until the sender holds the receiver's answer,
// which the receiver sends after decoding.
struct Ends {
  LinkSecurity receiver = PlainText{}, sender = PlainText{};
};

Ends curve_ends() {
  const CurveKeys server = generate_curve_keys(), client = generate_curve_keys();
  return {CurveServer{server, std::make_shared<ClientAllowList>(std::vector<std::string>{client.public_key})},
          CurveClient{client, server.public_key}};
}

std::vector<double> time_pairs(FrameProtocol protocol, const std::vector<SourceFrame>& frames, int repeat,
                               const Ends& ends = {}) {
  FrameLinkConfig config;
  config.protocol = protocol;
  config.endpoint = "tcp://127.0.0.1:*";
  config.reply_timeout = Milliseconds(5000);
  config.sender_name = "bench";
  config.security = ends.receiver;
  auto receiver = make_frame_receiver(config, frames.front().intrinsics);
  config.endpoint = receiver->endpoint();
  config.security = ends.sender;
  auto sender = make_frame_sender(config);
  std::atomic<bool> stop = false;
  std::thread serve([&] {
    while (!stop) {
      try {
        receiver->receive(Milliseconds(20));
      } catch (const Error&) {
        // a bench frame the receiver refuses shows up as a failed send
      }
    }
  });
  std::vector<double> times;
  for (int r = -1; r < repeat; ++r) {  // r = -1: warm-up
    for (const SourceFrame& f : frames) {
      std::uint64_t sequence = 0;
      const double ms = time_ms([&] {
        const FrameMessage m = sender->encode_for_link(f.color_bgr, f.depth, f.intrinsics, ++sequence, {now_ns(), 0});
        if (!sender->send(m).delivered) throw Error(ErrorCode::peer_timeout, "bench frame not delivered");
        return m.depth.size();
      });
      if (r >= 0) times.push_back(ms);
    }
  }
  stop = true;
  serve.join();
  return times;
}

}  // namespace

void run_transport_bench(const std::string& data_dir, int repeat, const std::string& json_path) {
  std::vector<SourceFrame> frames;
  try {
    frames = load_frame_source("data:" + data_dir);
  } catch (const Error&) {
    std::cout << "no real frames in " << data_dir << ": benchmarking the synthetic scene\n";
    frames = load_frame_source("synthetic");
  }
  std::erase_if(frames, [&](const SourceFrame& f) { return !(f.intrinsics == frames.front().intrinsics); });
  const std::vector<double> native = time_pairs(FrameProtocol::native, frames, repeat);
  const std::vector<double> imagezmq = time_pairs(FrameProtocol::imagezmq, frames, repeat);
  const std::vector<double> curve = time_pairs(FrameProtocol::native, frames, repeat, curve_ends());
  const double ratio = median(imagezmq) / std::max(median(native), 1e-9);
  const double curve_ratio = median(curve) / std::max(median(native), 1e-9);
  std::cout << "swoop bench --transport: " << frames.size() << " frame pair(s) like " << frames.front().name << ", "
            << repeat << " runs each, loopback TCP, encode + transit + decode per pair, medians\n"
            << std::fixed << std::setprecision(2) << "  native (one message, jpeg q95 + rvl_zstd)   " << std::setw(8)
            << median(native) << " ms\n"
            << "  imagezmq (two REQ round trips, jpeg + png 2)" << std::setw(8) << median(imagezmq) << " ms\n"
            << "  native over CURVE (authenticated, encrypted)" << std::setw(8) << median(curve) << " ms\n"
            << "  native is " << std::setprecision(1) << ratio << "x faster than imagezmq; CURVE costs "
            << std::setprecision(2) << median(curve) - median(native) << " ms a pair (" << curve_ratio
            << "x plain text)\n";
  if (json_path.empty()) return;
  std::ofstream out(json_path);
  out << nlohmann::json{{"data_dir", data_dir},
                        {"pairs", frames.size()},
                        {"repeat", repeat},
                        {"native_median_ms", median(native)},
                        {"imagezmq_median_ms", median(imagezmq)},
                        {"native_curve_median_ms", median(curve)},
                        {"speedup", ratio},
                        {"curve_over_plain", curve_ratio}}
             .dump(2)
      << "\n";
  if (!out) throw Error(ErrorCode::unreadable_file, json_path + ": cannot write");
}

}  // namespace swoop::app
