#pragma once
// The checks with real model files, which run only where a user has put them (models/ or $SWOOP_MODEL_DIR).

#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>
#include <string>

#include "io/real_data.h"
#include "segmentation/instance.h"
#include "segmentation/target_rules.h"
#include "support/test_data.h"

namespace swoop::test {

inline std::string model_dir() {
  const char* env = std::getenv("SWOOP_MODEL_DIR");
  return env ? env : std::string(SWOOP_SOURCE_DIR) + "/models";
}

// The segmenter finds the mustard bottle of the GraspNet frames, matching its exact mask.
inline void expect_finds_the_mustard_bottle(const std::function<std::vector<Instance>(const cv::Mat&)>& segment) {
  const RealFrame frame = load_real_frame(real_masked_frames(data_dir()).at(3));  // mustard
  const auto instances = segment(frame.color_bgr);
  const auto bottle = select_target(instances, "bottle", TargetPolicy::highest_score);
  ASSERT_TRUE(bottle);
  EXPECT_GT(mask_iou(instances[*bottle].mask, frame.mask), 0.6);
}

}  // namespace swoop::test
