#include "recording/frame_recording.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "sim/synthetic_scene.h"
#include "support/test_data.h"

namespace swoop {
namespace {

FrameMessage frame(std::uint64_t sequence) {
  static const SyntheticFrame scene = render_bottle_scene();
  return encode_frame(scene.color_bgr, scene.depth, scene.intrinsics, sequence,
                      {static_cast<std::int64_t>(sequence) * 1000, static_cast<std::int64_t>(sequence) * 1000 + 1});
}

TEST(FrameRecording, FramesComeBackBitExactInOrder) {
  const std::string path = (test::temp_dir("recording") / "stream.swoop").string();
  {
    FrameRecordingWriter writer(path);
    for (std::uint64_t i = 1; i <= 3; ++i) writer.write(frame(i));
    EXPECT_EQ(writer.frames_written(), 3u);
  }
  FrameRecordingReader reader(path);
  for (int pass = 0; pass < 2; ++pass) {
    for (std::uint64_t i = 1; i <= 3; ++i) {
      const auto got = reader.next();
      ASSERT_TRUE(got.has_value());
      const FrameMessage want = frame(i);
      EXPECT_EQ(got->header, want.header);
      EXPECT_EQ(got->color, want.color);
      EXPECT_EQ(got->depth, want.depth);
    }
    EXPECT_FALSE(reader.next().has_value());
    reader.rewind();
  }
}

TEST(FrameRecording, TruncatedAndForeignFilesAreNamedErrors) {
  const auto dir = test::temp_dir("recording_bad");
  const std::string path = (dir / "cut.swoop").string();
  {
    FrameRecordingWriter writer(path);
    writer.write(frame(1));
  }
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 10);
  FrameRecordingReader reader(path);
  EXPECT_EQ(test::error_code_of([&] { reader.next(); }), ErrorCode::truncated_payload);

  const std::string foreign = (dir / "foreign.swoop").string();
  std::ofstream(foreign) << "PNG not a recording";
  EXPECT_EQ(test::error_code_of([&] { FrameRecordingReader{foreign}; }), ErrorCode::unsupported_format);
  EXPECT_EQ(test::error_code_of([&] { FrameRecordingReader{(dir / "absent").string()}; }), ErrorCode::file_not_found);
}

TEST(FrameRecording, RestampChangesTheTimesAndNothingElse) {
  const FrameMessage m = frame(5);
  const std::string restamped = restamp_frame_header(m.header, {123, 456});
  EXPECT_EQ(frame_times_of(restamped).capture_ns, 123);
  EXPECT_EQ(frame_times_of(restamped).send_ns, 456);
  const DecodedFrame f = decode_frame(test::bytes_of(restamped), m.color, m.depth);
  EXPECT_EQ(f.sequence, 5u);
  EXPECT_EQ(test::error_code_of([&] { restamp_frame_header("garbage\xff", {}); }), ErrorCode::corrupt_payload);
}

}  // namespace
}  // namespace swoop
