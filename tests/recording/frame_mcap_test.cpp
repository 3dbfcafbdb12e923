// Camera frames in MCAP: what the official readers decode from our file with the
// schemas it carries, what our own reader replays from it, whole and cut short.

#include "recording/frame_mcap.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "sim/synthetic_scene.h"
#include "support/npm_tools.h"
#include "support/test_data.h"

namespace swoop {
namespace {

constexpr int kFrames = 12;

struct Recorded {
  std::vector<FrameMessage> payloads;
  std::vector<DecodedFrame> frames;
};

// Twelve synthetic frames (about 0.8 MB each in the file: several 4 MiB chunks), written and closed.
Recorded record_frames(const std::string& path, RecordProfile profile = RecordProfile::foxglove) {
  Recorded r;
  FrameMcapWriter mcap(path, profile);
  for (int i = 0; i < kFrames; ++i) {
    SyntheticSceneConfig scene;
    scene.seed = static_cast<std::uint32_t>(i + 1);
    scene.depth_noise_m = 0.001;
    const SyntheticFrame f = render_bottle_scene(scene);
    const std::int64_t captured = 1'700'000'000'000'000'000 + i * 66'000'000;
    r.payloads.push_back(encode_frame(f.color_bgr, f.depth, f.intrinsics, static_cast<std::uint64_t>(i + 1),
                                      {captured, captured + 1'000'000}));
    const FrameMessage& m = r.payloads.back();
    r.frames.push_back(decode_frame(std::span(reinterpret_cast<const std::uint8_t*>(m.header.data()), m.header.size()),
                                    m.color, m.depth));
    mcap.write(m, r.frames.back(), captured + 5'000'000);
  }
  mcap.close();
  return r;
}

nlohmann::json checksum(std::span<const std::uint8_t> bytes) {
  std::uint64_t sum = 0;
  for (std::uint8_t b : bytes) sum = (sum + b) % 65521;
  return {bytes.size(), sum};
}

std::span<const std::uint8_t> bytes_of(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

TEST(FrameMcap, FoxgloveSchemasDecodeInTheOfficialReaderToWhatWasRecorded) {
  SWOOP_SKIP_WITHOUT_NPM_TOOLS();
  const std::string path = (test::temp_dir("frame_mcap_official") / "frames.mcap").string();
  const Recorded r = record_frames(path);
  const test::CommandResult result = test::run_node("mcap_frames.mjs", {path});
  ASSERT_EQ(result.status, 0) << "the official reader or the file's own schemas refused it";
  const nlohmann::json topics = nlohmann::json::parse(result.output);
  const auto& color = topics["/camera/color/compressed"];
  const auto& depth = topics["/camera/depth/image"];
  const auto& native = topics["/swoop/frame"];
  const auto& calibration = topics["/camera/color/camera_info"];
  EXPECT_EQ(color["schema"], "foxglove.CompressedImage");
  EXPECT_EQ(depth["schema"], "foxglove.RawImage");
  EXPECT_EQ(native["schema"], "swoop.recording.NativeFrame");
  EXPECT_EQ(calibration["schema"], "foxglove.CameraCalibration");
  ASSERT_EQ(calibration["messages"].size(), kFrames);
  ASSERT_EQ(color["messages"].size(), kFrames);
  ASSERT_EQ(depth["messages"].size(), kFrames);
  ASSERT_EQ(native["messages"].size(), kFrames);
  for (int i = 0; i < kFrames; ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    const DecodedFrame& f = r.frames[static_cast<std::size_t>(i)];
    const auto& c = color["messages"][static_cast<std::size_t>(i)];
    EXPECT_EQ(c["format"], "jpeg");
    EXPECT_EQ(c["frame_id"], "camera");
    EXPECT_EQ(c["data"], checksum(r.payloads[static_cast<std::size_t>(i)].color));  // the JPEG as received
    EXPECT_EQ(c["timestamp"], nlohmann::json({f.times.capture_ns / 1'000'000'000, f.times.capture_ns % 1'000'000'000}));
    EXPECT_EQ(c["publishTime"], std::to_string(f.times.capture_ns));
    EXPECT_EQ(c["logTime"], std::to_string(f.times.capture_ns + 5'000'000));
    const auto& d = depth["messages"][static_cast<std::size_t>(i)];
    EXPECT_EQ(d["width"], f.depth.cols);
    EXPECT_EQ(d["height"], f.depth.rows);
    EXPECT_EQ(d["encoding"], "16UC1");
    EXPECT_EQ(d["step"], f.depth.cols * 2);
    EXPECT_EQ(d["data"], checksum({f.depth.data, f.depth.total() * 2}));
    const auto& n = native["messages"][static_cast<std::size_t>(i)];
    EXPECT_EQ(n["header"], checksum(bytes_of(r.payloads[static_cast<std::size_t>(i)].header)));
    EXPECT_EQ(n["depth"], checksum(r.payloads[static_cast<std::size_t>(i)].depth));
    const auto& k = calibration["messages"][static_cast<std::size_t>(i)];
    EXPECT_EQ(k["frame_id"], "camera");
    EXPECT_EQ(k["width"], f.intrinsics.width_px);
    EXPECT_EQ(k["height"], f.intrinsics.height_px);
    EXPECT_EQ(k["distortion_model"], "plumb_bob");
    EXPECT_EQ(k["K"], nlohmann::json({f.intrinsics.fx_px, 0.0, f.intrinsics.cx_px, 0.0, f.intrinsics.fy_px,
                                      f.intrinsics.cy_px, 0.0, 0.0, 1.0}));
    ASSERT_EQ(k["P"].size(), 12u);
    EXPECT_EQ(k["P"][2], f.intrinsics.cx_px);
    EXPECT_EQ(k["R"][4], 1.0);
  }
}

void expect_same(const FrameMessage& a, const FrameMessage& b) {
  EXPECT_EQ(a.header, b.header);
  EXPECT_EQ(a.color, b.color);
  EXPECT_EQ(a.depth, b.depth);
}

TEST(FrameMcap, ReplaysTheNativeFramesByteForByteAndStartsOver) {
  const std::string path = (test::temp_dir("frame_mcap_replay") / "frames.mcap").string();
  const Recorded r = record_frames(path);
  FrameMcapReader reader(path);
  for (int pass = 0; pass < 2; ++pass) {
    for (const FrameMessage& expected : r.payloads) {
      const auto got = reader.next();
      ASSERT_TRUE(got.has_value());
      expect_same(*got, expected);
    }
    EXPECT_FALSE(reader.next().has_value());
    EXPECT_EQ(reader.bytes_lost(), 0u);
    reader.rewind();
  }
}

TEST(FrameMcap, ARecordingCutShortReplaysUpToItsLastWholeChunkAndSaysWhatWasLost) {
  const auto dir = test::temp_dir("frame_mcap_cut");
  const std::string path = (dir / "frames.mcap").string(), cut = (dir / "cut.mcap").string();
  const Recorded r = record_frames(path);
  const auto size = std::filesystem::file_size(path);
  std::filesystem::copy_file(path, cut);
  std::filesystem::resize_file(cut, size * 7 / 10);  // the recorder killed mid-write
  FrameMcapReader reader(cut);
  std::size_t replayed = 0;
  while (const auto frame = reader.next()) expect_same(*frame, r.payloads[replayed++]);
  EXPECT_GT(replayed, 0u);
  EXPECT_LT(replayed, static_cast<std::size_t>(kFrames));
  EXPECT_GT(reader.bytes_lost(), 0u);
  EXPECT_LT(reader.bytes_lost(), size);
}

TEST(FrameMcap, BadFilesAreNamedErrors) {
  const auto dir = test::temp_dir("frame_mcap_bad");
  EXPECT_EQ(test::error_code_of([&] { FrameMcapReader((dir / "none.mcap").string()); }), ErrorCode::file_not_found);
  const std::string text = (dir / "text.mcap").string();
  std::ofstream(text) << "not an mcap file at all";
  EXPECT_EQ(test::error_code_of([&] { FrameMcapReader{text}; }), ErrorCode::unsupported_format);
  const std::string path = (dir / "frames.mcap").string();
  record_frames(path);
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(2000);  // inside the first chunk's compressed records
  f.put('\x5A');
  f.close();
  EXPECT_EQ(test::error_code_of([&] {
              FrameMcapReader reader(path);
              while (reader.next()) {
              }
            }),
            ErrorCode::corrupt_payload);
}

// MCAP's records by hand: opcode, length, body.
std::string mcap_record(std::uint8_t opcode, const std::string& body) {
  std::string out(1, static_cast<char>(opcode));
  for (int i = 0; i < 8; ++i) out += static_cast<char>((body.size() >> (8 * i)) & 0xFF);
  return out + body;
}

// A chunk holding `records` uncompressed, CRC 0 (not computed).
std::string uncompressed_chunk(const std::string& records) {
  std::string body(16, '\0');  // message start and end times
  for (int i = 0; i < 8; ++i) body += static_cast<char>((records.size() >> (8 * i)) & 0xFF);
  body += std::string(4, '\0') + std::string(4, '\0');  // CRC, compression ""
  for (int i = 0; i < 8; ++i) body += static_cast<char>((records.size() >> (8 * i)) & 0xFF);
  return mcap_record(0x06, body + records);
}

// A chunk in a chunk in a chunk: MCAP forbids it, and each level could expand by a chunk's 64 MiB.
TEST(FrameMcap, AChunkInsideAChunkIsRefused) {
  const auto path = (test::temp_dir("frame_mcap_nested") / "nested.mcap").string();
  std::ofstream(path, std::ios::binary) << std::string("\x89MCAP0\r\n", 8)
                                        << uncompressed_chunk(uncompressed_chunk(uncompressed_chunk("")));
  std::string message;
  EXPECT_EQ(test::error_code_of(
                [&] {
                  FrameMcapReader reader(path);
                  while (reader.next()) {
                  }
                },
                &message),
            ErrorCode::corrupt_payload);
  EXPECT_NE(message.find("chunk inside a chunk"), std::string::npos) << message;
}

// The ROS 2 profile: a reader that knows only the file's own ros2msg schemas decodes every frame as realsense-ros
// and image_transport would have published it (tests/npm/mcap_ros2.mjs); swoop's replay refuses it by name.
TEST(FrameMcap, TheRos2ProfileDecodesFromItsOwnSchemasAsRos2MessagesAndIsNotReplayed) {
  SWOOP_SKIP_WITHOUT_NPM_TOOLS();
  const std::string path = (test::temp_dir("frame_mcap_ros2") / "frames.mcap").string();
  const Recorded r = record_frames(path, RecordProfile::ros2);
  const test::CommandResult result = test::run_node("mcap_ros2.mjs", {path});
  ASSERT_EQ(result.status, 0) << result.output;
  const nlohmann::json topics = nlohmann::json::parse(result.output)["topics"];
  EXPECT_EQ(topics.size(), 4u) << topics.dump().substr(0, 400);
  EXPECT_EQ(topics["/camera/color/image_raw/compressed"]["schema"], "sensor_msgs/msg/CompressedImage");
  EXPECT_EQ(topics["/swoop/target"]["schema"], "geometry_msgs/msg/PoseStamped");
  const auto& colors = topics["/camera/color/image_raw/compressed"]["messages"];
  const auto& depths = topics["/camera/aligned_depth_to_color/image_raw"]["messages"];
  const auto& infos = topics["/camera/color/camera_info"]["messages"];
  ASSERT_EQ(colors.size(), static_cast<std::size_t>(kFrames));
  ASSERT_EQ(depths.size(), static_cast<std::size_t>(kFrames));
  ASSERT_EQ(infos.size(), static_cast<std::size_t>(kFrames));
  for (int i = 0; i < kFrames; ++i) {
    const DecodedFrame& f = r.frames[static_cast<std::size_t>(i)];
    const nlohmann::json stamp = {{"sec", f.times.capture_ns / 1'000'000'000},
                                  {"nanosec", f.times.capture_ns % 1'000'000'000}};
    const auto& color = colors[i]["message"];
    EXPECT_EQ(color["header"]["stamp"], stamp);
    EXPECT_EQ(color["header"]["frame_id"], "camera");
    EXPECT_EQ(color["data"], checksum(r.payloads[static_cast<std::size_t>(i)].color)) << "the JPEG as received";
    const auto& depth = depths[i]["message"];
    EXPECT_EQ(depth["encoding"], "16UC1");
    EXPECT_EQ(depth["width"], f.depth.cols);
    EXPECT_EQ(depth["step"], f.depth.cols * 2);
    EXPECT_EQ(depth["data"], checksum({f.depth.data, f.depth.total() * 2})) << "the depth, decoded";
    const auto& info = infos[i]["message"];
    EXPECT_EQ(info["k"][0], f.intrinsics.fx_px);
    EXPECT_EQ(info["k"][5], f.intrinsics.cy_px);
    EXPECT_EQ(info["p"][6], f.intrinsics.cy_px);
  }
  FrameMcapReader replay(path);
  EXPECT_EQ(test::error_code_of([&] { replay.next(); }), ErrorCode::unsupported_format);
}

}  // namespace
}  // namespace swoop
