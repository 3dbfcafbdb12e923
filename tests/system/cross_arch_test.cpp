// The drone side as the drone runs it: built for aarch64 (`bash scripts/cross_build.sh aarch64`, into
// build-aarch64/) and run under qemu-user-static beside this x86-64 build: what its codecs, cloud stage and
// perception make of the same inputs, bit for bit (a network's numbers within tolerances), the aarch64 camera
// feeding the x86-64 vision server and bridge over CURVE, as the drone's computer feeds the ground station, and
// both on aarch64, as fully onboard. Skipped, saying so, without that build or qemu.

#include <gtest/gtest.h>

#include <array>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <set>
#include <sstream>

#include "support/library_replies.h"
#include "support/system_run.h"

namespace swoop {
namespace {

namespace fs = std::filesystem;
using test::System;

const char* const kQemu = "/usr/bin/qemu-aarch64-static";
// ONNX Runtime's official arm64 library, where scripts/cross_build.sh installs it for the emulated programs.
const fs::path kOnnxRuntimeArm64 = "/opt/swoop/onnxruntime-1.30.0-arm64";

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

// How far numbers may part between the builds, by the unit their line's name ends in: a network's by a pixel of a
// box, a hundredth of a score, a millimetre of a target, class ids not at all; the geometric plan's target by a
// picometre (the last bit of a coordinate: Eigen fuses multiply-adds on NEON only).
double tolerance_of(const std::string& name) {
  if (name.ends_with("_px")) return 1.0;
  if (name.ends_with("_1")) return 0.01;
  if (name.ends_with("_mm")) return 1.0;
  if (name.ends_with("_m")) return 1e-12;
  return 0.0;
}

std::vector<double> numbers_after(std::istringstream& in) {
  std::vector<double> values;
  for (double v = 0; in >> v;) values.push_back(v);
  return values;
}

// "name digest" lines must be equal; "name = v ..." lines equal in count and within the name's tolerance.
void expect_same_result(const std::string& arm, const std::string& x86) {
  std::istringstream a(arm), x(x86);
  std::string name, other, mark;
  a >> name >> mark;
  x >> other;
  ASSERT_EQ(name, other);
  if (mark != "=") {
    EXPECT_EQ(arm, x86) << "aarch64 parts from x86-64";
    return;
  }
  x >> mark;
  const std::vector<double> got = numbers_after(a), want = numbers_after(x);
  ASSERT_EQ(got.size(), want.size()) << arm << "\n" << x86;
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i], want[i], tolerance_of(name)) << name << "[" << i << "]\n" << arm << "\n" << x86;
  }
}

// JPEG, RVL+zstd, PNG, compressedDepth, the cloud stage (deprojection, voxel grid, radius filter, axes), the
// geometric segmenter's masks and the grasp plan on an integer pattern, the synthetic scene and the real masked
// frames, when there are some; and YOLOX-Nano on ONNX Runtime (its official arm64 library) with its plan.
TEST(CrossArch, TheCodecsCloudStageAndPerceptionGiveTheX86Results) {
  SWOOP_SKIP_WITHOUT_AARCH64();
  const std::string data = std::string(" '") + SWOOP_TEST_DATA_DIR + "'";
  const auto x86 = lines_of(std::string("'") + SWOOP_DIGESTS_EXE + "'" + data);
  std::ostringstream emulated;
  emulated << "SWOOP_ONNXRUNTIME_LIBRARY='" << (kOnnxRuntimeArm64 / "lib/libonnxruntime.so.1").string() << "' " << kQemu
           << " '" << (aarch64_build() / "tests" / "swoop-test-digests").string() << "'" << data;
  const auto arm = lines_of(emulated.str());
  ASSERT_GE(x86.size(), 26u) << "the pattern and the synthetic scene at least";
  ASSERT_EQ(arm.size(), x86.size());
  std::size_t approximate = 0;
  for (std::size_t i = 0; i < x86.size(); ++i) {
    expect_same_result(arm[i], x86[i]);
    approximate += x86[i].find(" = ") != std::string::npos;
  }
  std::cout << x86.size() << " results compared, " << approximate << " of them within tolerances\n";
  if (x86.back().starts_with("yolox skipped")) std::cout << "YOLOX-Nano not compared: " << x86.back() << "\n";
  if (x86.size() < 40) std::cout << "real frames not found at " << SWOOP_TEST_DATA_DIR << ": compared without them\n";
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

// Where x86-64 has an AVX2 clone (core/cpu_dispatch.h), aarch64 has the plain code, vectorised for NEON by the
// compiler where the loop allows: the voxel grid's cells, two doubles a lane.
TEST(CrossArch, TheVoxelGridsCellLoopIsVectorisedForNeon) {
  SWOOP_SKIP_WITHOUT_AARCH64();
  const auto lanes = lines_of("aarch64-linux-gnu-objdump -d -C '" +
                              (aarch64_build() / "src" / "libswoop_cloud.a").string() + "'" + R"( |
      awk '/^[0-9a-f]+ </ { inside = index($0, "VoxelDownsample::apply") > 0; next } inside' |
      grep -cE '(fdiv|fsub|fcvtzs)[[:space:]]+v[0-9]+\.2d')");
  ASSERT_EQ(lanes.size(), 1u);
  EXPECT_GE(std::stoi(lanes.front()), 10) << "NEON instructions on doubles in VoxelDownsample::apply";
}

// Fully onboard: camera and vision server both aarch64 binaries (under qemu, so a reply takes seconds, not
// milliseconds), the bridge x86-64; every target what this build's library plans for the frame.
TEST(CrossArch, AnAarch64CameraAndVisionServerServeTheBridgeOverCurve) {
  SWOOP_SKIP_WITHOUT_AARCH64();
  const System sys("system_cross_arch_onboard");
  auto bridge = sys.bridge("bridge.csv");
  auto vision = sys.vision_run_by({kQemu, (aarch64_build() / "src" / "swoop-vision").string()}, "replies.csv",
                                  {"--smoothing", "none"});
  auto camera = sys.camera_run_by({kQemu, (aarch64_build() / "src" / "swoop-camera").string()}, "camera.log", {}, "2");
  ASSERT_TRUE(sys.more("replies.csv", "kind", "target", 6, 180.0)) << vision->log() << camera->log();
  for (auto* p : {camera.get(), vision.get(), bridge.get()}) p->signal(SIGTERM);
  EXPECT_EQ(camera->wait(10), 0) << camera->log();
  EXPECT_EQ(vision->wait(20), 0) << vision->log();
  bridge->wait(10);
  EXPECT_NE(vision->log().find("(CURVE server (2 allowed clients))"), std::string::npos) << vision->log();
  test::expect_replies_match_library(sys.rows("replies.csv"), load_frame_source("synthetic"), 30.0);
}

// scripts/install_drone.sh run with `words` (the binary, the keys' folder, options, "--", the command's own), each
// quoted for the shell, and --root: what it prints.
std::vector<std::string> install_drone(const std::vector<std::string>& words, const fs::path& root) {
  std::ostringstream line;
  line << "bash '" << SWOOP_SOURCE_DIR << "/scripts/install_drone.sh'";
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i == 2) line << " --root '" << root.string() << "'";  // after the binary and the keys
    line << " '" << words[i] << "'";
  }
  if (words.size() == 2) line << " --root '" << root.string() << "'";
  line << " 2>&1; echo rc=$?";
  return lines_of(line.str());
}

// Into a staging root (as when an image is built): what it says last, and the unit it wrote.
std::string staged_unit(const System& sys, const fs::path& root, const std::string& name,
                        const std::vector<std::string>& words) {
  const auto said = install_drone(words, root);
  EXPECT_EQ(said.back(), "rc=0");
  if (said.size() >= 2) {
    EXPECT_NE(said[said.size() - 2].find(name + ".service under"), std::string::npos) << said[said.size() - 2];
  }
  EXPECT_TRUE(fs::exists(root / "usr/local/bin" / name)) << sys.dir;
  std::ifstream unit(root / "etc/systemd/system" / (name + ".service"));
  const std::string text{std::istreambuf_iterator<char>(unit), std::istreambuf_iterator<char>()};
  EXPECT_NE(text.find("Restart=always"), std::string::npos) << text;
  return text;
}

fs::perms permissions_of(const fs::path& p) { return fs::status(p).permissions() & fs::perms::all; }

// The camera: the binary, the keys with the secret one readable by its owner only, and a unit whose ExecStart is
// swoop camera with the keys and the arguments given, quoted for systemd.
TEST(DroneInstall, TheBinaryTheKeysAndAUnitThatStartsTheCamera) {
  const System sys("drone_install");
  const fs::path root = sys.dir / "root", keys = sys.dir / "drone_keys";
  fs::create_directories(keys);
  fs::copy_file(sys.dir / "keys" / "camera.key_secret", keys / "camera.key_secret");
  fs::copy_file(sys.dir / "keys" / "vision.key", keys / "vision.key");
  const std::string text = staged_unit(sys, root, "swoop-camera",
                                       {SWOOP_CAMERA_EXE, keys.string(), "--", "--endpoint", "tcp://10.0.0.2:5555",
                                        "--source", "folder:/srv/my frames"});
  EXPECT_EQ(permissions_of(root / "etc/swoop/keys/camera.key_secret"), fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_NE(text.find(R"(ExecStart=/usr/local/bin/swoop-camera --curve-key /etc/swoop/keys/camera.key_secret )"
                      R"(--curve-server /etc/swoop/keys/vision.key "--endpoint" "tcp://10.0.0.2:5555" )"
                      R"("--source" "folder:/srv/my frames")"
                      "\n"),
            std::string::npos)
      << text;
}

// Vision on the drone (fully onboard): its secret key, the clients it admits, ONNX Runtime's arm64 installation
// where the aarch64 build looks for it, its manifest still true, the models where the unit says, and the unit.
TEST(DroneInstall, TheVisionServerItsClientsAndOnnxRuntime) {
  const fs::path& onnxruntime = kOnnxRuntimeArm64;
  if (!fs::exists(onnxruntime / "SWOOP_MANIFEST.sha256")) {
    GTEST_SKIP() << "skipped: no " << onnxruntime << " (bash scripts/cross_build.sh aarch64)";
  }
  const System sys("drone_install_vision");
  const fs::path root = sys.dir / "root", keys = sys.dir / "drone_keys";
  fs::create_directories(keys / "clients");
  fs::copy_file(sys.dir / "keys" / "vision.key_secret", keys / "vision.key_secret");
  fs::copy_file(sys.dir / "keys" / "camera.key", keys / "clients" / "camera.key");
  const fs::path models = sys.dir / "models";
  fs::create_directories(models / "yolox_nano");
  std::ofstream(models / "yolox_nano" / "yolox_nano.onnx") << "weights";
  const std::string text =
      staged_unit(sys, root, "swoop-vision",
                  {SWOOP_VISION_EXE, keys.string(), "--onnxruntime", onnxruntime.string(), "--models", models.string(),
                   "--", "--endpoint", "tcp://127.0.0.1:5555", "--segment", "yolox"});
  EXPECT_EQ(permissions_of(root / "etc/swoop/keys/vision.key_secret"), fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_TRUE(fs::exists(root / "etc/swoop/keys/clients/camera.key"));
  EXPECT_NE(text.find(R"(ExecStart=/usr/local/bin/swoop-vision --curve-key /etc/swoop/keys/vision.key_secret )"
                      R"(--curve-clients /etc/swoop/keys/clients "--endpoint" "tcp://127.0.0.1:5555" )"
                      R"("--segment" "yolox")"
                      "\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\nEnvironment=SWOOP_MODEL_DIR=/usr/local/share/swoop/models\n"), std::string::npos) << text;
  EXPECT_TRUE(fs::exists(root / "usr/local/share/swoop/models/yolox_nano/yolox_nano.onnx"));
  const fs::path installed = root / "opt/swoop/onnxruntime-1.30.0";
  EXPECT_EQ(lines_of("cd '" + installed.string() + "' && sha256sum --quiet -c SWOOP_MANIFEST.sha256 && echo ok"),
            std::vector<std::string>{"ok"});
}

// What the aarch64 binaries link (readelf), by the arm64 package that holds each library (dpkg), is what
// install_drone.sh installs on the drone, or part of Debian's base (the C and C++ runtimes).
TEST(DroneInstall, InstallsThePackageOfEveryLibraryTheBinariesLink) {
  SWOOP_SKIP_WITHOUT_AARCH64();
  for (const char* exe : {"swoop-camera", "swoop-vision"}) {
    const std::string binary = (aarch64_build() / "src" / exe).string();
    const auto listed =
        lines_of("bash '" + std::string(SWOOP_SOURCE_DIR) + "/scripts/install_drone.sh' '" + binary + "' --packages");
    ASSERT_EQ(listed.size(), 1u);
    std::istringstream words(listed.front() + " libc6 libstdc++6 libgcc-s1");
    const std::set<std::string> installed{std::istream_iterator<std::string>(words), {}};
    const auto needed = lines_of("aarch64-linux-gnu-readelf -d '" + binary + "'" + R"( |
        sed -n 's/.*Shared library: \[\(.*\)\]/\1/p' | while read -r lib; do
          dpkg -S "*/aarch64-linux-gnu/$lib" | sed -n 's/^\([^:]*\):arm64: .*/\1/p' | head -1
        done)");
    EXPECT_GE(needed.size(), 10u) << exe;
    for (const std::string& package : needed) EXPECT_TRUE(installed.contains(package)) << exe << " links " << package;
  }
}

// A binary of another name, keys missing, or a server that would admit no one: refused, saying which, nothing
// staged.
TEST(DroneInstall, RefusesAnotherBinaryOrMissingKeys) {
  const System sys("drone_install_refused");
  const fs::path root = sys.dir / "root";
  const auto other = install_drone({SWOOP_EXE, (sys.dir / "keys").string()}, root);
  EXPECT_NE(other.front().find("is neither swoop-camera nor swoop-vision"), std::string::npos) << other.front();
  EXPECT_EQ(other.back(), "rc=2");
  const fs::path partial = sys.dir / "partial_keys";  // the secret key, no clients
  fs::create_directories(partial);
  fs::copy_file(sys.dir / "keys" / "vision.key_secret", partial / "vision.key_secret");
  const auto missing = install_drone({SWOOP_VISION_EXE, partial.string()}, root);
  EXPECT_NE(missing.front().find("partial_keys/clients not found"), std::string::npos) << missing.front();
  EXPECT_EQ(missing.back(), "rc=2");
  fs::create_directories(partial / "clients");
  const auto nobody = install_drone({SWOOP_VISION_EXE, partial.string()}, root);
  EXPECT_NE(nobody.front().find("holds no public key"), std::string::npos) << nobody.front();
  EXPECT_EQ(nobody.back(), "rc=2");
  EXPECT_FALSE(fs::exists(root));
}

}  // namespace
}  // namespace swoop
