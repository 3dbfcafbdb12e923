// The drone's link is Wi-Fi: both links of a run (camera -> vision, vision -> bridge) cross a proxy that throttles,
// delays, stalls and resets them (support/wifi_proxy.h), with CURVE on and each process at its own defaults, as a
// user runs them. In one run, phase after phase: targets keep coming while data still moves, the links come back
// after each stall and reset, and no target is ever sent about a frame older than the freshness limit.

#include <gtest/gtest.h>

#include <csignal>
#include <iomanip>
#include <iostream>

#include "core/clock.h"
#include "support/system_run.h"
#include "support/wifi_proxy.h"

namespace swoop {
namespace {

using namespace std::chrono_literals;
using test::LinkShape;
using test::System;
using test::operator+;

struct Phase {
  const char* name;
  LinkShape shape;
  std::chrono::milliseconds stall{0};
  bool reset = false;          // 300 ms into the phase, at 5 Mbit/s (so a frame is crossing), then as loopback again
  double least_targets_per_s;  // what still gets through fresh (0: every frame arrives too old to be a target)
  std::chrono::milliseconds length;
  std::int64_t start_ns = 0, end_ns = 0, disturbed_until_ns = 0;
  std::size_t camera_reopens = 0, vision_link_events = 0;
};

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

double seconds_of(std::int64_t ns) { return static_cast<double>(ns) * 1e-9; }

constexpr double kMaxFrameAgeS = 0.5;  // vision's default (vision.max_frame_age_s)

TEST(WifiLinks, TargetsKeepComingThroughThrottlingStallsAndResetsAndNoneIsStale) {
  System sys("system_wifi");
  test::WifiProxy camera_link(sys.frame_port), bridge_link(sys.bridge_port);
  sys.camera_sends_to = camera_link.port();
  sys.vision_reaches_bridge_at = bridge_link.port();
  // Every process at its own defaults (timeouts, heartbeats), as a user runs them.
  auto bridge =
      sys.start("bridge.log", std::vector<std::string>{"bridge", "--bind", test::loopback(sys.bridge_port), "--rate",
                                                       "20", "--csv", (sys.dir / "bridge.csv").string(), "--quiet"} +
                                  sys.client_keys("bridge"));
  auto vision = sys.vision("replies.csv");
  auto camera = std::make_unique<test::Process>(
      SWOOP_CAMERA_EXE,
      std::vector<std::string>{"--endpoint", test::loopback(camera_link.port()), "--fps", "15"} + sys.client_keys(),
      sys.dir / "camera.log");
  ASSERT_TRUE(sys.more("replies.csv", "kind", "target", 5, 20.0)) << vision->log() << camera->log();

  // REQ/REP in lockstep: the camera sends its next frame when the last is answered, so a slow link carries fewer
  // frames, each older. At 5 Mbit/s a frame pair takes ~0.3 s to cross: with 100 ms more it arrives near the 0.5 s
  // freshness limit (one target a second here, one in five seconds on a loaded CI machine); with 200 ms of latency a
  // frame is about 0.5 s old by the time the bridge next asks, so vision answers "Nothing (stale)", as it must.
  // Whatever the shape, no link may be dropped while data still moves.
  std::vector<Phase> phases{
      {"loopback", {}, 0ms, false, 5.0, 3000ms},
      {"20 Mbit/s, 50 ms", {20e6, 50ms}, 0ms, false, 2.0, 4000ms},
      {"5 Mbit/s, 100 ms", {5e6, 100ms}, 0ms, false, 0.0, 5000ms},  // at the limit's edge: a loaded machine tips it
      {"20 Mbit/s, 200 ms", {20e6, 200ms}, 0ms, false, 0.0, 5000ms},
      {"stall 1 s", {}, 1000ms, false, 2.0, 4000ms},
      {"stall 3 s", {}, 3000ms, false, 2.0, 6000ms},
      {"stall 6 s", {}, 6000ms, false, 2.0, 9000ms},
      {"reset mid-frame", {5e6, 0ms}, 0ms, true, 2.0, 4000ms},
  };
  const auto both = [&](const auto& act) {
    for (test::WifiProxy* link : {&camera_link, &bridge_link}) act(*link);
  };
  for (Phase& p : phases) {
    const std::size_t reopens = count_of(camera->log(), "link reopened");
    const std::size_t events = count_of(vision->log(), " link tcp://");
    p.start_ns = now_ns();
    both([&](test::WifiProxy& l) { l.shape(p.shape); });
    if (p.stall.count() > 0) both([&](test::WifiProxy& l) { l.stall(p.stall); });
    p.disturbed_until_ns = p.start_ns + std::chrono::nanoseconds(p.stall).count();
    if (p.reset) {
      std::this_thread::sleep_for(300ms);
      both([](test::WifiProxy& l) { l.reset_all(); });
      both([](test::WifiProxy& l) { l.shape({}); });
      p.disturbed_until_ns = now_ns();
    }
    std::this_thread::sleep_until(std::chrono::steady_clock::now() + p.length -
                                  std::chrono::nanoseconds(now_ns() - p.start_ns));
    p.end_ns = now_ns();
    p.camera_reopens = count_of(camera->log(), "link reopened") - reopens;
    p.vision_link_events = count_of(vision->log(), " link tcp://") - events;
  }
  for (auto* p : {camera.get(), vision.get(), bridge.get()}) p->signal(SIGTERM);
  EXPECT_EQ(vision->wait(10), 0) << vision->log();
  camera->wait(10);
  bridge->wait(10);

  const auto rows = sys.rows("replies.csv");
  std::cout << std::left << std::setw(18) << "phase"
            << " targets/s  recovery  camera reopens  vision link events\n";
  for (const Phase& p : phases) {
    std::size_t targets = 0;
    std::optional<double> recovery_s;  // from the disturbance's end to the first target about a frame after it
    for (const auto& r : rows) {
      const std::int64_t replied = std::stoll(r.at("replied_ns")), captured = std::stoll(r.at("frame_captured_ns"));
      if (r.at("kind") != "target" || replied < p.start_ns || replied >= p.end_ns) continue;
      ++targets;
      if (!recovery_s && captured > p.disturbed_until_ns) recovery_s = seconds_of(replied - p.disturbed_until_ns);
    }
    const double seconds = seconds_of(p.end_ns - p.start_ns);
    std::cout << std::setw(18) << p.name << std::setw(11) << std::fixed << std::setprecision(1)
              << static_cast<double>(targets) / seconds << std::setw(10)
              << (recovery_s ? std::to_string(*recovery_s).substr(0, 4) + " s" : "never") << std::setw(16)
              << p.camera_reopens << p.vision_link_events << "\n";
    if (p.stall.count() == 0 && !p.reset) {  // data still moves: no link may be dropped
      EXPECT_EQ(p.camera_reopens, 0u) << p.name << ": the camera's link was dropped\n" << camera->log();
      EXPECT_EQ(p.vision_link_events, 0u) << p.name << ": a link of vision's was dropped\n" << vision->log();
    }
    if (p.least_targets_per_s == 0.0) continue;
    EXPECT_TRUE(recovery_s.has_value()) << p.name << ": no target after the disturbance\n"
                                        << vision->log() << sys.dir / "bridge.log";
    if (recovery_s) {
      EXPECT_LT(*recovery_s, 3.0) << p.name;
    }
    EXPECT_GE(static_cast<double>(targets) / seconds, p.least_targets_per_s) << p.name;
  }
  // Never a target (new or repeated) about a frame older than the freshness limit when it was sent.
  double oldest_s = 0.0;
  for (const auto& r : rows) {
    if (r.at("kind") != "target" && r.at("kind") != "repeat") continue;
    const double age_s = seconds_of(std::stoll(r.at("replied_ns")) - std::stoll(r.at("frame_captured_ns")));
    oldest_s = std::max(oldest_s, age_s);
    EXPECT_LE(age_s, kMaxFrameAgeS + 0.05)
        << "a stale target sent: " << r.at("kind") << " of frame " << r.at("frame_sequence");
  }
  std::cout << "the oldest frame a sent target was about: " << std::setprecision(0) << oldest_s * 1000 << " ms\n";
}

}  // namespace
}  // namespace swoop
