#pragma once
// What the end-to-end tests check the vision server's replies against: the library's own plan of the frame each
// reply names, with the pose it was given (a reply CSV's rows, `swoop vision --reply-csv`).

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sources/open_frame_source.h"
#include "support/csv.h"
#include "support/test_data.h"
#include "vision/perception.h"

namespace swoop::test {

inline double cell(const CsvRow& row, const std::string& column) { return std::stod(row.at(column)); }
inline std::int64_t cell_ns(const CsvRow& row, const std::string& column) { return std::stoll(row.at(column)); }

inline DronePose pose_of(const CsvRow& r) {
  return {{cell(r, "pose_x_m"), cell(r, "pose_y_m"), cell(r, "pose_z_m")},
          {cell(r, "pose_roll_rad"), cell(r, "pose_pitch_rad"), cell(r, "pose_yaw_rad")}};
}

// Every target reply equals the library's plan on the frame it names, with the pose it was given;
// every reply rests on a frame younger than the maximum age.
inline void expect_replies_match_library(const std::vector<CsvRow>& replies, const std::vector<SourceFrame>& frames,
                                         double max_age_s) {
  const PerceptionConfig config;
  Perception perception(config);
  std::size_t checked = 0;
  for (const CsvRow& r : replies) {
    if (r.at("kind") != "target" && r.at("kind") != "repeat") continue;
    EXPECT_LE(static_cast<double>(cell_ns(r, "replied_ns") - cell_ns(r, "frame_captured_ns")) * 1e-9, max_age_s);
    if (r.at("kind") != "target") continue;
    const auto sequence = static_cast<std::size_t>(std::stoull(r.at("frame_sequence")));
    const SourceFrame& f = frames[(sequence - 1) % frames.size()];
    const FramePerception want = perception.run(f.color_bgr, f.depth, f.intrinsics, pose_of(r));
    ASSERT_TRUE(want.usable()) << f.name << ": " << want.reason;
    const Eigen::Vector3d got{cell(r, "raw_x_m"), cell(r, "raw_y_m"), cell(r, "raw_z_m")};
    EXPECT_LT((got - want.plan.target_world.metres).norm(), 1e-6) << f.name << " frame " << sequence;
    ++checked;
  }
  EXPECT_GT(checked, 5u);
}

}  // namespace swoop::test
