#include "sources/frame_source.h"

#include <gtest/gtest.h>

#include <fstream>

#include "io/image_io.h"
#include "io/json_config.h"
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

}  // namespace
}  // namespace swoop
