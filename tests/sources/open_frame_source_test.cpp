#include "sources/open_frame_source.h"

#include <gtest/gtest.h>

#include <fstream>

#include "io/image_io.h"
#include "io/json_config.h"
#include "recording/frame_recording.h"
#include "sim/synthetic_scene.h"
#include "support/test_data.h"

namespace swoop {
namespace {

TEST(FrameSource, SyntheticFramesDifferOnlyInTheirNoise) {
  const auto frames = load_frame_source("synthetic");
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_EQ(frames[0].intrinsics, d455_color_640x480());
  EXPECT_GT(cv::countNonZero(frames[0].depth != frames[1].depth), 0);
}

TEST(FrameSource, FolderPairsColourWithDepthInNameOrderWithItsIntrinsics) {
  const auto dir = test::temp_dir("folder_source");
  const SyntheticFrame f = render_bottle_scene();
  for (const char* name : {"b", "a"}) {
    write_image((dir / (std::string(name) + "_color.png")).string(), f.color_bgr);
    write_image((dir / (std::string(name) + "_depth.png")).string(), f.depth);
  }
  write_image((dir / "lonely_color.png").string(), f.color_bgr);  // no depth: not a frame
  CameraIntrinsics k = f.intrinsics;
  k.fx_px = 400.0;
  std::ofstream(dir / "intrinsics.json") << to_json(k).dump();
  const auto frames = load_frame_source("folder:" + dir.string());
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].name, "a");
  EXPECT_DOUBLE_EQ(frames[1].intrinsics.fx_px, 400.0);
  EXPECT_EQ(cv::countNonZero(frames[1].depth != f.depth), 0);
}

TEST(FrameSource, RealDataFramesCarryTheirOwnCameras) {
  SWOOP_SKIP_WITHOUT_DATA();
  const auto frames = load_frame_source("data:" + test::data_dir());
  ASSERT_FALSE(frames.empty());
  for (const SourceFrame& f : frames) {
    EXPECT_EQ(f.depth.cols, f.intrinsics.width_px) << f.name;
    EXPECT_EQ(f.color_bgr.size(), f.depth.size()) << f.name;
  }
}

TEST(FrameSource, UnknownSpecsAndEmptyFoldersAreNamedErrors) {
  EXPECT_EQ(test::error_code_of([] { load_frame_source("realsense"); }), ErrorCode::invalid_argument);
  EXPECT_EQ(test::error_code_of([] { load_frame_source("folder:/nonexistent"); }), ErrorCode::file_not_found);
  const auto empty = test::temp_dir("folder_empty");
  EXPECT_EQ(test::error_code_of([&] { load_frame_source("folder:" + empty.string()); }), ErrorCode::file_not_found);
}

TEST(OpenFrameSource, HandsOutTheFramesInOrderThenNothingAndStartsOver) {
  const auto frames = load_frame_source("synthetic");
  const auto source = open_frame_source("synthetic");
  for (const SourceFrame& expected : frames) {
    const auto f = source->next();
    ASSERT_TRUE(f.has_value());
    EXPECT_EQ(std::get<SourceFrame>(*f).name, expected.name);
  }
  EXPECT_FALSE(source->next().has_value());
  source->rewind();
  EXPECT_EQ(std::get<SourceFrame>(*source->next()).name, frames.front().name);
}

TEST(OpenFrameSource, ARecordingGivesItsMessagesAsRecorded) {
  const std::string path = (test::temp_dir("recording_source") / "two.rec").string();
  const SourceFrame f = load_frame_source("synthetic").front();
  std::vector<FrameMessage> written;
  {
    FrameRecordingWriter writer(path);
    for (std::uint64_t n = 1; n <= 2; ++n) {
      written.push_back(encode_frame(f.color_bgr, f.depth, f.intrinsics, n, {1000, 1000}));
      writer.write(written.back());
    }
  }
  const auto source = open_frame_source("recording:" + path);
  for (const FrameMessage& expected : written) {
    const auto got = source->next();
    ASSERT_TRUE(got.has_value());
    const auto& message = std::get<FrameMessage>(*got);
    EXPECT_EQ(message.header, expected.header);
    EXPECT_EQ(message.depth, expected.depth);
  }
  EXPECT_FALSE(source->next().has_value());
  EXPECT_EQ(test::error_code_of([] { open_frame_source("recording:/nonexistent.rec"); }), ErrorCode::file_not_found);
}

}  // namespace
}  // namespace swoop
