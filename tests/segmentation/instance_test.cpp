#include "segmentation/instance.h"

#include <gtest/gtest.h>

#include "segmentation/target_rules.h"

namespace swoop {
namespace {

Instance make(const std::string& name, float score, double depth_m, int pixels) {
  Instance i;
  i.class_name = name;
  i.score = score;
  i.median_depth_m = depth_m;
  i.mask = cv::Mat::zeros(10, 10, CV_8UC1);
  i.mask(cv::Rect(0, 0, pixels, 1)).setTo(255);
  return i;
}

TEST(TargetSelection, EachPolicyPicksItsInstance) {
  const std::vector<Instance> found = {make("cup", 0.9f, 0.5, 2), make("bottle", 0.6f, 2.0, 9),
                                       make("bottle", 0.8f, 1.5, 3), make("bottle", 0.7f, 1.0, 5)};
  EXPECT_EQ(select_target(found, "bottle", TargetPolicy::first), 1u);
  EXPECT_EQ(select_target(found, "bottle", TargetPolicy::highest_score), 2u);
  EXPECT_EQ(select_target(found, "bottle", TargetPolicy::nearest), 3u);
  EXPECT_EQ(select_target(found, "bottle", TargetPolicy::largest), 1u);
  EXPECT_EQ(select_target(found, "", TargetPolicy::highest_score), 0u);
  EXPECT_FALSE(select_target(found, "teddy bear", TargetPolicy::highest_score));
  EXPECT_FALSE(select_target({}, "", TargetPolicy::nearest));
}

TEST(TargetSelection, InstancesWithoutAMaskAreNeverChosenAndSaySo) {
  std::vector<Instance> found = {make("bottle", 0.9f, 0.0, 0), make("bottle", 0.4f, 1.0, 5), make("cup", 0.8f, 0, 0)};
  found[0].mask_problem = "no object in the depth of its box";
  found[2].mask_problem = "its box's depth is mostly support";
  EXPECT_EQ(select_target(found, "bottle", TargetPolicy::highest_score), 1u);
  EXPECT_EQ(select_target(found, "", TargetPolicy::highest_score), 1u);
  EXPECT_FALSE(select_target(found, "cup", TargetPolicy::highest_score));
  EXPECT_EQ(refusal_note(found, "cup"), "; cup 2: its box's depth is mostly support");
  EXPECT_EQ(refusal_note(found, ""),
            "; bottle 0: no object in the depth of its box; cup 2: its box's depth is mostly support");
}

TEST(TargetSelection, NamesRoundTrip) {
  for (TargetPolicy p :
       {TargetPolicy::first, TargetPolicy::highest_score, TargetPolicy::nearest, TargetPolicy::largest}) {
    EXPECT_EQ(kTargetPolicyNames.parse(kTargetPolicyNames.name(p)), p);
  }
  EXPECT_THROW(kTargetPolicyNames.parse("random"), std::invalid_argument);
}

}  // namespace
}  // namespace swoop
