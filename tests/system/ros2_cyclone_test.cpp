// swoop's ROS 2 topics with a second DDS implementation: Cyclone DDS (Debian's, the DDS under rmw_cyclonedds), in
// a process of its own (tests/cyclone/cyclone_peer.cpp) with the message types as rosidl writes them for DDS.
// Between two implementations nothing goes through shared memory: every sample crosses UDP, as between two
// machines. Both directions: Cyclone hears and decodes vision's outputs; a Cyclone camera publishing realsense-ros's
// topics (raw 640 x 480 at 30 Hz, and image_transport's compressed ones) feeds vision, measured against a Cyclone
// reader beside it; and both in ROS 2's localhost-only mode.

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <regex>

#include "codec/compressed_depth.h"
#include "codec/jpeg_codec.h"
#include "sources/open_frame_source.h"
#include "support/ros2_frames.h"
#include "support/ros2_tools.h"
#include "support/system_run.h"
#include "support/test_data.h"

namespace swoop {
namespace {

using test::System;
using Json = nlohmann::json;
namespace fs = std::filesystem;

std::vector<Json> json_lines(const fs::path& path, const std::string& topic = "") {
  std::vector<Json> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    const Json j = Json::parse(line, nullptr, false);
    if (j.is_discarded()) continue;  // a line being written
    if (topic.empty() || j.value("topic", "") == topic) out.push_back(j);
  }
  return out;
}

// The Cyclone listener: `topics` as TOPIC=KIND, each sample a line of `out`.
std::unique_ptr<test::Process> cyclone_listener(const System& sys, int domain, const std::string& out,
                                                const std::vector<std::string>& topics,
                                                const std::vector<std::string>& env = {}) {
  std::vector<std::string> args{"listen", std::to_string(domain), "120", (sys.dir / out).string()};
  args.insert(args.end(), topics.begin(), topics.end());
  return std::make_unique<test::Process>(SWOOP_CYCLONE_PEER_EXE, args, sys.dir / (out + ".log"), env);
}

void stop(std::initializer_list<test::Process*> processes) {
  for (auto* p : processes) p->signal(SIGTERM);
  for (auto* p : processes) p->wait(10);
}

Eigen::Vector3d xyz(const Json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

TEST(Ros2WithCyclone, CycloneHearsAndDecodesEveryOutputTopicAndTheTargetsAreTheBridges) {
  const int domain = test::exclusive_domain();
  System sys("system_cyclone_out", test::Links::plain);
  auto listener = cyclone_listener(sys, domain, "heard.jsonl",
                                   {"/swoop/target=pose", "/swoop/estimate=pose", "/swoop/detections=detections",
                                    "/swoop/object_cloud=cloud", "/tf=tf"});
  auto bridge = sys.bridge("bridge.csv");
  auto vision = sys.vision("replies.csv", {"--ros2", "--ros2-domain", std::to_string(domain)});
  auto camera = sys.camera("camera.log");
  const fs::path heard = sys.dir / "heard.jsonl";
  ASSERT_TRUE(test::eventually(
      [&] {
        return json_lines(heard, "/swoop/target").size() >= 5 && json_lines(heard, "/swoop/object_cloud").size() >= 3 &&
               json_lines(heard, "/tf").size() >= 5;
      },
      30.0))
      << "Cyclone heard " << json_lines(heard).size() << " samples\n"
      << vision->log() << listener->log();
  stop({camera.get(), vision.get(), bridge.get(), listener.get()});

  const auto sent = test::targets_sent_by(sys.rows("replies.csv"), "frame_captured_ns");
  std::size_t compared = 0;
  for (const Json& t : json_lines(heard, "/swoop/target")) {
    EXPECT_EQ(t["header"]["frame_id"], "world");
    const auto was_sent =
        test::is_a_target_sent(sent, std::to_string(t["header"]["stamp_ns"].get<std::int64_t>()), xyz(t["position"]));
    if (!was_sent) continue;  // the CSV not yet flushed for it
    EXPECT_TRUE(*was_sent) << "Cyclone decoded a target the bridge was never sent: " << t.dump();
    ++compared;
  }
  EXPECT_GE(compared, 3u);
  EXPECT_FALSE(json_lines(heard, "/swoop/estimate").empty());

  std::size_t with_target = 0;
  for (const Json& d : json_lines(heard, "/swoop/detections")) {
    if (d["detections"].empty()) continue;
    ++with_target;
    const Json& first = d["detections"][0];
    EXPECT_FALSE(first["results"][0]["class_id"].get<std::string>().empty());
    EXPECT_GT(first["size"][2].get<double>(), 0.01);
  }
  EXPECT_GE(with_target, 1u);
  const Json cloud = json_lines(heard, "/swoop/object_cloud").back();
  EXPECT_EQ(cloud["header"]["frame_id"], "world");
  EXPECT_GT(cloud["width"].get<int>(), 50);
  EXPECT_EQ(cloud["point_step"], 16);
  EXPECT_EQ(cloud["data_bytes"].get<int>(), cloud["width"].get<int>() * 16);
  EXPECT_EQ(cloud["fields"].size(), 4u);
  EXPECT_LT((xyz(cloud["first_point"]) - xyz(json_lines(heard, "/swoop/target").back()["position"])).norm(), 0.3)
      << "a cloud point far from the target: the floats are misread";
  const Json tf = json_lines(heard, "/tf").back()["transforms"][0];
  EXPECT_EQ(tf["header"]["frame_id"], "world");
  EXPECT_EQ(tf["child_frame_id"], "body");
}

// The mounting as ROS 2 tools expect it: a Cyclone node that starts after vision has been planning for a while,
// reading /tf_static as tf2_ros's static listener does, still gets body -> camera (reliable, transient local),
// once; /tf has world -> body only. config/ros_flu.json: a mounting a rotation says.
TEST(Ros2WithCyclone, ANodeThatJoinsLaterGetsTheMountingOnTfStatic) {
  const int domain = test::exclusive_domain();
  System sys("system_cyclone_tf_static", test::Links::plain);
  const std::string config = std::string(SWOOP_SOURCE_DIR) + "/config/ros_flu.json";
  auto bridge = sys.bridge("bridge.csv");
  auto vision = sys.vision("replies.csv", {"--ros2", "--ros2-domain", std::to_string(domain), "--config", config});
  auto camera = sys.camera("camera.log");
  ASSERT_TRUE(sys.more("replies.csv", "kind", "target", 5)) << vision->log();
  auto late = cyclone_listener(sys, domain, "late.jsonl", {"/tf_static=tf_static", "/tf=tf"});
  const fs::path heard = sys.dir / "late.jsonl";
  ASSERT_TRUE(test::eventually(
      [&] { return !json_lines(heard, "/tf_static").empty() && json_lines(heard, "/tf").size() >= 3; }, 30.0))
      << "the late node heard " << json_lines(heard).size() << " samples\n"
      << vision->log() << late->log();
  std::this_thread::sleep_for(std::chrono::seconds(1));
  stop({camera.get(), vision.get(), bridge.get(), late.get()});
  EXPECT_NE(vision->log().find("latched on /tf_static"), std::string::npos) << vision->log();

  const auto statics = json_lines(heard, "/tf_static");
  ASSERT_EQ(statics.size(), 1u) << "sent once";
  ASSERT_EQ(statics[0]["transforms"].size(), 1u);
  const Json& mounting = statics[0]["transforms"][0];
  EXPECT_EQ(mounting["header"]["frame_id"], "body");
  EXPECT_EQ(mounting["child_frame_id"], "camera");
  // ros_flu.json's camera: 0.1267 m forward, 0.01 m left, 0.09 m down, its optical axis 30 degrees below forward.
  EXPECT_LT((xyz(mounting["translation"]) - Eigen::Vector3d(0.1267, 0.01, -0.09)).norm(), 1e-9);
  const Json& q = mounting["rotation"];
  const Eigen::Quaterniond rotation(q[3].get<double>(), q[0].get<double>(), q[1].get<double>(), q[2].get<double>());
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  EXPECT_TRUE((rotation * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d(c, 0, -s), 1e-9));
  EXPECT_TRUE((rotation * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d(0, -1, 0), 1e-9));
  for (const Json& tf : json_lines(heard, "/tf")) {
    ASSERT_EQ(tf["transforms"].size(), 1u) << tf.dump();
    EXPECT_EQ(tf["transforms"][0]["child_frame_id"], "body");
  }
}

// The frames as the Cyclone camera reads them (cyclone_peer.cpp's camera mode).
void write_frames(const fs::path& dir, const std::vector<SourceFrame>& frames, bool compressed) {
  fs::create_directories(dir);
  Json cameras = Json::array();
  for (std::size_t n = 0; n < frames.size(); ++n) {
    const SourceFrame& f = frames[n];
    const CameraIntrinsics& k = f.intrinsics;
    cameras.push_back({{"width", k.width_px},
                       {"height", k.height_px},
                       {"k", {k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1}},
                       {"d", std::vector<double>(k.coeffs.begin(), k.coeffs.end())}});
    const auto write = [&](const std::string& name, const void* data, std::size_t size) {
      std::ofstream(dir / (std::to_string(n) + name), std::ios::binary)
          .write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
    };
    if (compressed) {
      const auto jpeg = encode_jpeg_bgr(f.color_bgr, 95);
      const auto depth = encode_compressed_depth(f.depth, {CompressedDepthCodec::rvl});
      write(".jpg", jpeg.data(), jpeg.size());
      write(".cdepth", depth.data.data(), depth.data.size());
      write(".cdepth.format", depth.format.data(), depth.format.size());
    } else {
      cv::Mat rgb;
      cv::cvtColor(f.color_bgr, rgb, cv::COLOR_BGR2RGB);
      write(".rgb", rgb.data, rgb.total() * rgb.elemSize());
      write(".depth", f.depth.data, f.depth.total() * f.depth.elemSize());
    }
  }
  const Eigen::Vector3d p = test::stand_in_pose().position_m;
  std::ofstream(dir / "camera.json") << Json{{"pose", {p.x(), p.y(), p.z()}}, {"cameras", cameras}}.dump();
}

// The counts in vision's summary line of its ROS 2 camera.
struct CameraTally {
  long colour = -1, depth = -1, pairs = -1;
};
CameraTally tally_in(const std::string& log) {
  std::smatch m;
  static const std::regex line(R"(ROS 2 camera: (\d+) colour, (\d+) depth, \d+ camera_info message\(s\), (\d+) frame)");
  CameraTally t;
  for (auto it = std::sregex_iterator(log.begin(), log.end(), line); it != std::sregex_iterator(); ++it) {
    t = {std::stol((*it)[1]), std::stol((*it)[2]), std::stol((*it)[3])};  // the last: the final summary
  }
  return t;
}

constexpr int kFramesSent = 101;

// A Cyclone camera sends 101 frames at 30 Hz to vision, with a Cyclone reader beside: vision takes as many of
// them as that reader does (today's loss of raw images: 2-15 of 101), and each estimate vision publishes is the
// library's plan of the frame of its stamp.
void expect_frames_from_cyclone(const std::vector<SourceFrame>& frames, bool compressed, const std::string& name) {
  const int domain = test::exclusive_domain();
  System sys(name, test::Links::plain);
  write_frames(sys.dir / "frames", frames, compressed);
  const std::string colour_topic =
      compressed ? "/camera/camera/color/image_raw/compressed=compressed" : "/camera/camera/color/image_raw=image";
  auto beside = cyclone_listener(sys, domain, "beside.jsonl", {colour_topic, "/swoop/estimate=pose"});
  std::vector<std::string> args{"--ros2-camera", "/camera/camera", "--ros2-pose",         "/drone/pose",
                                "--ros2",        "--ros2-domain",  std::to_string(domain)};
  if (compressed) args.push_back("--ros2-compressed");
  auto vision = sys.vision("replies.csv", args);
  ASSERT_TRUE(test::eventually([&] { return vision->log().find("ROS 2 topics") != std::string::npos; }, 20.0))
      << vision->log();
  test::Process camera(SWOOP_CYCLONE_PEER_EXE,
                       {"camera", std::to_string(domain), (sys.dir / "frames").string(),
                        compressed ? "compressed" : "raw", std::to_string(kFramesSent), "30"},
                       sys.dir / "camera.jsonl");
  ASSERT_EQ(camera.wait(60), 0) << camera.log();
  std::this_thread::sleep_for(std::chrono::seconds(1));  // the last estimates
  stop({vision.get(), beside.get()});

  const std::size_t beside_heard =
      json_lines(sys.dir / "beside.jsonl", colour_topic.substr(0, colour_topic.find('='))).size();
  const CameraTally got = tally_in(vision->log());
  std::cout << "of " << kFramesSent << " frames, the Cyclone reader beside heard " << beside_heard << ", vision took "
            << got.colour << " colour, " << got.depth << " depth images, " << got.pairs << " pairs\n";
  EXPECT_GE(beside_heard, static_cast<std::size_t>(kFramesSent * 9 / 10)) << "the machine itself lost frames";
  EXPECT_GE(got.colour, static_cast<long>(beside_heard) * 9 / 10) << vision->log();
  EXPECT_GE(got.depth, static_cast<long>(beside_heard) * 9 / 10) << vision->log();
  EXPECT_GE(got.pairs, static_cast<long>(beside_heard) * 8 / 10) << vision->log();

  std::map<std::int64_t, int> frame_at;  // stamp -> frame
  for (const Json& sent : json_lines(sys.dir / "camera.jsonl")) frame_at[sent["stamp_ns"]] = sent["frame"];
  const PerceptionConfig defaults;
  Perception library(defaults);
  std::size_t compared = 0;
  for (const Json& estimate : json_lines(sys.dir / "beside.jsonl", "/swoop/estimate")) {
    const auto found = frame_at.find(estimate["header"]["stamp_ns"].get<std::int64_t>());
    ASSERT_NE(found, frame_at.end()) << "an estimate stamped with no frame's stamp: " << estimate.dump();
    const SourceFrame& f = frames[static_cast<std::size_t>(found->second)];
    // Raw images arrive bit for bit; JPEG colour moves the geometric segmenter's mask by a pixel here and there.
    EXPECT_LT((xyz(estimate["position"]) - test::library_target(library, f)).norm(), compressed ? 5e-3 : 1e-6)
        << f.name;
    if (++compared == 10) break;  // each a library run: enough
  }
  EXPECT_GE(compared, 3u) << vision->log();
}

class FromCycloneCamera : public ::testing::TestWithParam<bool> {};

TEST_P(FromCycloneCamera, VisionTakesTheFramesACycloneReaderBesideItGetsAndPlansThemAsTheLibrary) {
  const bool compressed = GetParam();
  expect_frames_from_cyclone(load_frame_source("synthetic"), compressed,
                             compressed ? "system_cyclone_in_compressed" : "system_cyclone_in_raw");
}

INSTANTIATE_TEST_SUITE_P(RawAndImageTransport, FromCycloneCamera, ::testing::Values(false, true));

TEST(FromCycloneCameraData, TheRealRecordingsRawFromCycloneArriveAndPlanAsTheLibrary) {
  SWOOP_SKIP_WITHOUT_DATA();
  expect_frames_from_cyclone(load_frame_source("data:" + test::data_dir()), false, "system_cyclone_in_data");
}

// ROS 2's localhost-only mode on both sides (rmw_cyclonedds binds Cyclone to 127.0.0.1): vision must announce a
// loopback address, or the Cyclone node can answer nothing and hears none of the topics.
class LocalhostOnly : public ::testing::TestWithParam<const char*> {};

TEST_P(LocalhostOnly, ACycloneNodeInLocalhostOnlyModeHearsVision) {
  const int domain = test::exclusive_domain();
  System sys("system_cyclone_localhost", test::Links::plain);
  auto listener = cyclone_listener(sys, domain, "heard.jsonl", {"/swoop/estimate=pose"}, {"ROS_LOCALHOST_ONLY=1"});
  auto bridge = sys.bridge("bridge.csv");
  auto vision = sys.vision("replies.csv", {"--ros2", "--ros2-domain", std::to_string(domain)}, "vision", {GetParam()});
  auto camera = sys.camera("camera.log");
  EXPECT_TRUE(test::eventually([&] { return json_lines(sys.dir / "heard.jsonl").size() >= 3; }, 20.0))
      << vision->log() << listener->log();
  stop({camera.get(), vision.get(), bridge.get(), listener.get()});
  EXPECT_NE(vision->log().find("discovery on this machine only"), std::string::npos) << vision->log();
}

INSTANTIATE_TEST_SUITE_P(Humble_and_later, LocalhostOnly,
                         ::testing::Values("ROS_LOCALHOST_ONLY=1", "ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST"));

}  // namespace
}  // namespace swoop
