// The drone side as the drone runs it: built for aarch64 (`bash scripts/cross_build.sh aarch64`, into
// build-aarch64/) and run under qemu-user-static beside this x86-64 build: what its codecs and cloud stage make of
// the same inputs, bit for bit, and the aarch64 camera feeding the x86-64 vision server and bridge over CURVE, as
// the drone's computer feeds the ground station. Skipped, saying so, without that build or qemu.

#include <gtest/gtest.h>

#include <array>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "support/library_replies.h"
#include "support/system_run.h"

namespace swoop {
namespace {

namespace fs = std::filesystem;
using test::System;

const char* const kQemu = "/usr/bin/qemu-aarch64-static";

fs::path aarch64_build() {
  const char* dir = std::getenv("SWOOP_AARCH64_BUILD_DIR");
  return dir ? fs::path(dir) : fs::path(SWOOP_SOURCE_DIR) / "build-aarch64";
}

#define SWOOP_SKIP_WITHOUT_AARCH64()                                                         \
  if (!fs::exists(aarch64_build() / "src" / "swoop-camera") || !fs::exists(kQemu)) {         \
    GTEST_SKIP() << "skipped: no aarch64 build at " << aarch64_build() << " or no " << kQemu \
                 << " (bash scripts/cross_build.sh aarch64)";                                \
  }

std::vector<std::string> lines_of(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buffer{};
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe.get())) out.append(buffer.data(), n);
  std::vector<std::string> lines;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// JPEG, RVL+zstd, PNG, compressedDepth, and the cloud stage (deprojection, voxel grid, radius filter, axes) on an
// integer pattern, the synthetic scene and the real masked frames, when there are some.
TEST(CrossArch, TheCodecsAndTheCloudStageGiveTheX86ResultsBitForBit) {
  SWOOP_SKIP_WITHOUT_AARCH64();
  const std::string data = std::string(" '") + SWOOP_TEST_DATA_DIR + "'";
  const auto x86 = lines_of(std::string("'") + SWOOP_DIGESTS_EXE + "'" + data);
  const auto arm =
      lines_of(std::string(kQemu) + " '" + (aarch64_build() / "tests" / "swoop-test-digests").string() + "'" + data);
  ASSERT_GE(x86.size(), 26u) << "the pattern and the synthetic scene at least";
  ASSERT_EQ(arm.size(), x86.size());
  for (std::size_t i = 0; i < x86.size(); ++i) EXPECT_EQ(arm[i], x86[i]) << "aarch64 parts from x86-64";
  if (x86.size() == 26) std::cout << "real frames not found at " << SWOOP_TEST_DATA_DIR << ": compared without them\n";
}

TEST(CrossArch, AnAarch64CameraFeedsTheX86VisionServerOverCurve) {
  SWOOP_SKIP_WITHOUT_AARCH64();
  const System sys("system_cross_arch");
  auto bridge = sys.bridge("bridge.csv");
  auto vision = sys.vision("replies.csv", {"--smoothing", "none"});
  auto camera = sys.camera_run_by({kQemu, (aarch64_build() / "src" / "swoop-camera").string()}, "camera.log");
  ASSERT_TRUE(sys.more("replies.csv", "kind", "target", 10, 40.0)) << vision->log() << camera->log();
  for (auto* p : {camera.get(), vision.get(), bridge.get()}) p->signal(SIGTERM);
  EXPECT_EQ(camera->wait(10), 0) << camera->log();
  vision->wait(10);
  bridge->wait(10);
  EXPECT_NE(vision->log().find("(CURVE server (2 allowed clients))"), std::string::npos) << vision->log();
  test::expect_replies_match_library(sys.rows("replies.csv"), load_frame_source("synthetic"), 0.5);
}

// scripts/install_drone.sh into a staging root (as when an image is built): the binary, the keys with the secret
// one readable by its owner only, and a unit whose ExecStart is swoop camera with the keys and the arguments given,
// quoted for systemd.
TEST(DroneInstall, TheBinaryTheKeysAndAUnitThatStartsTheCamera) {
  const System sys("drone_install");
  const fs::path root = sys.dir / "root", keys = sys.dir / "drone_keys";
  fs::create_directories(keys);
  fs::copy_file(sys.dir / "keys" / "camera.key_secret", keys / "camera.key_secret");
  fs::copy_file(sys.dir / "keys" / "vision.key", keys / "vision.key");
  const std::string command = "bash '" + std::string(SWOOP_SOURCE_DIR) + "/scripts/install_drone.sh' '" +
                              SWOOP_CAMERA_EXE + "' '" + keys.string() + "' --root '" + root.string() +
                              "' -- --endpoint tcp://10.0.0.2:5555 --source 'folder:/srv/my frames' 2>&1";
  const auto said = lines_of(command);
  ASSERT_FALSE(said.empty());
  EXPECT_NE(said.back().find("swoop-camera.service under"), std::string::npos) << said.back();
  EXPECT_TRUE(fs::exists(root / "usr/local/bin/swoop-camera"));
  EXPECT_EQ(fs::status(root / "etc/swoop/keys/camera.key_secret").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
  std::ifstream unit(root / "etc/systemd/system/swoop-camera.service");
  const std::string text{std::istreambuf_iterator<char>(unit), std::istreambuf_iterator<char>()};
  EXPECT_NE(text.find(R"(ExecStart=/usr/local/bin/swoop-camera --curve-key /etc/swoop/keys/camera.key_secret )"
                      R"(--curve-server /etc/swoop/keys/vision.key "--endpoint" "tcp://10.0.0.2:5555" )"
                      R"("--source" "folder:/srv/my frames")"
                      "\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("Restart=always"), std::string::npos);
}

}  // namespace
}  // namespace swoop
