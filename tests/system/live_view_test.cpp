// End to end: `swoop vision --view` beside the camera and the bridge, watched by
// the official Foxglove client (@foxglove/ws-protocol) and by its own page in
// Debian's Chromium; what they show is checked against the replies the bridge got.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <csignal>
#include <map>
#include <nlohmann/json.hpp>

#include "support/npm_tools.h"
#include "support/system_run.h"

namespace swoop {
namespace {

using test::System;

// Each channel and its schema.
const std::map<std::string, std::string> kChannels{{"/camera/color/compressed", "foxglove.CompressedImage"},
                                                   {"/camera/depth/image", "foxglove.RawImage"},
                                                   {"/swoop/overlay/compressed", "foxglove.CompressedImage"},
                                                   {"/swoop/overlay/annotations", "foxglove.ImageAnnotations"},
                                                   {"/swoop/cloud", "foxglove.PointCloud"},
                                                   {"/swoop/scene", "foxglove.SceneUpdate"},
                                                   {"/tf", "foxglove.FrameTransforms"},
                                                   {"/swoop/target", "foxglove.PoseInFrame"},
                                                   {"/swoop/estimate", "foxglove.PoseInFrame"},
                                                   {"/camera/color/camera_info", "foxglove.CameraCalibration"},
                                                   {"/swoop/status", "swoop.Status"}};

// Frame sequence -> the target the bridge was sent for it (as sent, before smoothing: the plan's own).
std::map<std::uint64_t, Eigen::Vector3d> targets_sent(const System& sys, const std::string& csv) {
  std::map<std::uint64_t, Eigen::Vector3d> out;
  for (const auto& r : sys.rows(csv)) {
    if (r.at("kind") != "target") continue;
    out[std::stoull(r.at("frame_sequence"))] = {std::stod(r.at("raw_x_m")), std::stod(r.at("raw_y_m")),
                                                std::stod(r.at("raw_z_m"))};
  }
  return out;
}

struct ViewedRun {
  System sys{"system_live_view", test::Links::plain};
  int view_port = test::free_port();
  std::unique_ptr<test::Process> bridge = sys.bridge("replies_bridge.csv");
  std::unique_ptr<test::Process> vision, camera;

  explicit ViewedRun(const std::vector<std::string>& vision_flags = {})
      : vision(
            sys.vision("replies.csv", test::operator+
                       (std::vector<std::string>{"--view", "127.0.0.1:" + std::to_string(view_port)}, vision_flags))),
        camera(sys.camera("camera.log")) {}

  ~ViewedRun() {
    for (auto* p : {camera.get(), vision.get(), bridge.get()}) p->signal(SIGTERM);
    for (auto* p : {camera.get(), vision.get(), bridge.get()}) p->wait(10);
  }
  std::string url(const char* scheme) const {
    return std::string(scheme) + "://127.0.0.1:" + std::to_string(view_port) + "/";
  }
};

TEST(LiveView, TheOfficialClientDecodesEveryChannelAndItsTargetsAreTheBridges) {
  SWOOP_SKIP_WITHOUT_NPM_TOOLS();
  ViewedRun run;
  ASSERT_TRUE(run.sys.more("replies.csv", "kind", "target", 3)) << run.vision->log() << run.camera->log();
  const test::CommandResult result = test::run_node("foxglove_view.mjs", {run.url("ws"), "5"});
  ASSERT_EQ(result.status, 0) << "the client did not get 5 messages on every channel: " << result.output
                              << run.vision->log();
  const nlohmann::json view = nlohmann::json::parse(result.output);
  EXPECT_EQ(view["serverInfo"]["name"], "swoop vision");
  std::map<std::string, std::string> channels;
  for (const auto& c : view["channels"]) channels[c["topic"]] = c["schemaName"];
  EXPECT_EQ(channels, kChannels);
  EXPECT_TRUE(view["statuses"].empty()) << view["statuses"].dump();
  const auto& t = view["topics"];

  // Let the bridge's CSV catch up with the frames the view showed.
  ASSERT_TRUE(run.sys.more("replies.csv", "kind", "target", 3));
  const auto sent = targets_sent(run.sys, "replies.csv");
  std::map<std::string, Eigen::Vector3d> status_target_at;  // receive time -> the status's target
  std::size_t compared = 0;
  for (const auto& m : t["/swoop/status"]["messages"]) {
    const auto& plan = m["plan"];
    if (!plan["target"].get<bool>()) continue;
    const Eigen::Vector3d shown(plan["x_m"].get<double>(), plan["y_m"].get<double>(), plan["z_m"].get<double>());
    status_target_at[m["receiveTime"]] = shown;
    const auto found = sent.find(plan["sequence"].get<std::uint64_t>());
    if (found == sent.end()) continue;  // a plan the bridge never asked for (overwritten by a newer one)
    EXPECT_LT((found->second - shown).norm(), 1e-3) << "frame " << found->first;
    ++compared;
  }
  EXPECT_GE(compared, 2u);
  // The status of the same frame (same stamp), when the client has it; each channel is compared at least once.
  std::map<std::string, std::size_t> checked;
  const auto status_of = [&](const nlohmann::json& m, const char* topic) -> const Eigen::Vector3d* {
    const auto found = status_target_at.find(m["receiveTime"]);
    if (found == status_target_at.end()) return nullptr;
    ++checked[topic];
    return &found->second;
  };
  // The target is what the bridge was sent about its frame (stamped with the frame's capture), as sent.
  const auto sent_by_capture = test::targets_sent_by(run.sys.rows("replies.csv"), "frame_captured_ns");
  std::size_t targets_checked = 0;
  for (const auto& m : t["/swoop/target"]["messages"]) {
    EXPECT_EQ(m["frame_id"], "world");
    const std::optional<bool> was_sent = test::is_a_target_sent(sent_by_capture, m["receiveTime"].get<std::string>(),
                                                                test::xyz_of(m["pose"]["position"]));
    if (!was_sent) continue;
    EXPECT_TRUE(*was_sent) << "a target the bridge was never sent: " << m.dump();
    ++targets_checked;
  }
  EXPECT_GE(targets_checked, 1u);
  for (const auto& m : t["/swoop/estimate"]["messages"]) {
    EXPECT_EQ(m["frame_id"], "world");
    if (const Eigen::Vector3d* target = status_of(m, "estimate")) {
      EXPECT_LT((test::xyz_of(m["pose"]["position"]) - *target).norm(), 1e-9);
    }
  }
  for (const auto& m : t["/swoop/scene"]["messages"]) {
    const auto& entity = m["entities"][0];
    EXPECT_EQ(entity["frame_id"], "world");
    const Eigen::Vector3d* target = status_of(m, "scene");
    if (!target) continue;
    ASSERT_GE(entity["spheres"].size(), 3u) << "target and two contacts";
    EXPECT_LT((test::xyz_of(entity["spheres"][0]["pose"]["position"]) - *target).norm(), 1e-9);
    EXPECT_NE(entity["texts"][0]["text"].get<std::string>().find("opening"), std::string::npos);
  }
  for (const auto& m : t["/swoop/cloud"]["messages"]) {
    EXPECT_EQ(m["point_stride"], 16);
    ASSERT_GT(m["points"].size(), 50u);
    const Eigen::Vector3d* target = status_of(m, "cloud");
    if (!target) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : m["points"])
      mean += Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
    mean /= static_cast<double>(m["points"].size());
    EXPECT_LT((mean - *target).norm(), 0.1) << "the object's cloud, in world, around its target";
  }
  for (const char* topic : {"estimate", "scene", "cloud"}) EXPECT_GE(checked[topic], 1u) << topic;
  for (const char* image : {"/camera/color/compressed", "/swoop/overlay/compressed"}) {
    for (const auto& m : t[image]["messages"]) {
      EXPECT_EQ(m["format"], "jpeg");
      EXPECT_GT(m["data"][0].get<int>(), 1000);
    }
  }
  // The overlay's marks apart, in the camera image's pixels: the target and two contacts, outlines, the status.
  for (const auto& m : t["/swoop/overlay/annotations"]["messages"]) {
    ASSERT_GE(m["circles"].size(), 3u) << m.dump().substr(0, 300);
    for (const auto& c : m["circles"]) {
      EXPECT_GT(c["position"]["x"].get<double>(), 0.0);
      EXPECT_LT(c["position"]["x"].get<double>(), 640.0);
      EXPECT_LT(c["position"]["y"].get<double>(), 480.0);
    }
    const auto& outline = m["points"][0];
    EXPECT_EQ(outline["type"], 2) << "LINE_LOOP";
    EXPECT_GE(outline["points"].size(), 4u);
    EXPECT_NE(m["texts"].back()["text"].get<std::string>().find("width"), std::string::npos);
  }
  for (const auto& m : t["/tf"]["messages"]) {
    EXPECT_EQ(m["transforms"][0]["parent_frame_id"], "world");
    EXPECT_EQ(m["transforms"][0]["child_frame_id"], "body");
  }
}

TEST(LiveView, ItsOwnPageInChromiumShowsTheFrameAndTheTarget) {
  SWOOP_SKIP_WITHOUT_NPM_TOOLS();
  if (!std::filesystem::exists("/usr/bin/chromium"))
    GTEST_SKIP() << "no Chromium at /usr/bin/chromium (scripts/test.sh installs it)";
  ViewedRun run;
  ASSERT_TRUE(run.sys.more("replies.csv", "kind", "target", 3)) << run.vision->log();
  std::filesystem::create_directories("artifacts");
  const std::string screenshot = std::filesystem::absolute("artifacts/live_view_page.png").string();
  // The page shows the newest plan; the bridge is sent most but not all of them (a newer plan can replace one
  // between two requests): look again until the page shows one it was sent.
  nlohmann::json page;
  std::map<std::uint64_t, Eigen::Vector3d>::const_iterator found;
  std::map<std::uint64_t, Eigen::Vector3d> sent;
  for (int attempt = 0; attempt < 5; ++attempt) {
    const test::CommandResult result = test::run_node("view_page.mjs", {run.url("http"), screenshot});
    ASSERT_EQ(result.status, 0) << result.output << run.vision->log();
    page = nlohmann::json::parse(result.output);
    ASSERT_TRUE(run.sys.more("replies.csv", "kind", "target", 2));
    sent = targets_sent(run.sys, "replies.csv");
    found = sent.find(page["frame"].get<std::uint64_t>());
    if (found != sent.end()) break;
  }
  std::cout << "the page's screenshot: " << screenshot << "\n";
  EXPECT_TRUE(page["errors"].empty()) << page["errors"].dump();
  EXPECT_NE(page["connection"].get<std::string>().find("swoop vision"), std::string::npos);
  EXPECT_EQ(page["image"], nlohmann::json::array({640, 480}));
  EXPECT_TRUE(page["captioned"].get<bool>()) << "the picture never named the text's frame: " << page.dump();
  EXPECT_FALSE(page["picture_frame"].get<std::string>().empty());
  ASSERT_NE(found, sent.end()) << "the page's frame " << page["frame"] << " was never sent to the bridge";
  const Eigen::Vector3d shown(page["target"][0].get<double>(), page["target"][1].get<double>(),
                              page["target"][2].get<double>());
  // The target the bridge got for that frame, shown rounded to the millimetre.
  EXPECT_LT((found->second - shown).cwiseAbs().maxCoeff(), 0.5e-3 + 1e-6) << page.dump();
  EXPECT_TRUE(std::filesystem::exists(screenshot));
}

// --view-token-file: a viewer without the token (the official client at the bare address) is refused, one with it
// gets every channel, and the page opened at its token's address passes it on and shows the target.
TEST(LiveView, WithATokenFileOnlyWhoShowsTheTokenGetsInAndThePagePassesItOn) {
  SWOOP_SKIP_WITHOUT_NPM_TOOLS();
  const auto token_file = test::temp_dir("live_view_token") / "view.token";
  std::filesystem::remove(token_file);
  ViewedRun run({"--view-token-file", token_file.string()});
  ASSERT_TRUE(run.sys.more("replies.csv", "kind", "target", 3)) << run.vision->log();
  EXPECT_NE(run.vision->log().find("lets in only who shows its token (new, written to"), std::string::npos)
      << run.vision->log();
  const std::string token = test::read_text(token_file).substr(0, 32);
  EXPECT_NE(test::run_node("foxglove_view.mjs", {run.url("ws"), "1", "5"}).status, 0) << "in without the token";
  const test::CommandResult with = test::run_node("foxglove_view.mjs", {run.url("ws") + "?token=" + token, "2"});
  EXPECT_EQ(with.status, 0) << with.output;
  if (!std::filesystem::exists("/usr/bin/chromium")) GTEST_SKIP() << "no Chromium at /usr/bin/chromium";
  const std::string screenshot = (run.sys.dir / "page.png").string();
  const test::CommandResult page = test::run_node("view_page.mjs", {run.url("http") + "?token=" + token, screenshot});
  ASSERT_EQ(page.status, 0) << page.output;
  EXPECT_TRUE(nlohmann::json::parse(page.output)["errors"].empty()) << page.output;
}

}  // namespace
}  // namespace swoop
