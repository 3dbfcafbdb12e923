// What the ZMTP gate costs a frame: one native-sized request (header, 100 kB colour, 300 kB depth) and its
// "OK" over loopback TCP, to a REP bound directly and to the same REP behind a gate, in one run.

#include <benchmark/benchmark.h>

#include <thread>

#include "zmq/lazy_pirate.h"
#include "zmq/zmtp_gate.h"

namespace {

const swoop::Multipart& frame_sized_request() {
  static const swoop::Multipart parts{std::string(200, 'h'), std::string(100'000, 'c'), std::string(300'000, 'd')};
  return parts;
}

void round_trips(benchmark::State& state, swoop::ZmqSocket& rep, const std::string& endpoint) {
  std::atomic<bool> stop = false;
  std::thread serve([&] {
    while (!stop) {
      if (rep.receive(swoop::Milliseconds(20))) rep.send({"OK"});
    }
  });
  swoop::LazyPirateClient req({endpoint, swoop::EndpointRole::connect}, swoop::Milliseconds(2000));
  for (auto _ : state) {
    if (!req.request(frame_sized_request())) state.SkipWithError("no reply");
  }
  stop = true;
  serve.join();
}

void BM_FrameRoundTripDirect(benchmark::State& state) {
  swoop::ZmqSocket rep(swoop::SocketType::rep);
  rep.bind("tcp://127.0.0.1:*");
  round_trips(state, rep, rep.last_endpoint());
}
BENCHMARK(BM_FrameRoundTripDirect)->Unit(benchmark::kMicrosecond);

void BM_FrameRoundTripThroughTheGate(benchmark::State& state) {
  swoop::GuardedListener rep(swoop::SocketType::rep, "tcp://127.0.0.1:*",
                             {swoop::frame_message_bounds(3 + swoop::kReqEnvelopeParts, 640, 480)});
  round_trips(state, rep.socket(), rep.endpoint());
}
BENCHMARK(BM_FrameRoundTripThroughTheGate)->Unit(benchmark::kMicrosecond);

}  // namespace
