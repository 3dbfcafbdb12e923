// The planner on every cloud and RGB-D frame in ../shared/data: what must hold.

#include <gtest/gtest.h>

#include "grasp/grasp_planner.h"
#include "io/cloud_io.h"
#include "io/real_data.h"
#include "reference/open3d_reference.h"
#include "support/test_data.h"

namespace swoop {
namespace {

void expect_sane_plan(const GraspPlan& plan, const PlannerConfig& config) {
  ASSERT_FALSE(plan.object_cloud.empty());
  // The centroid lies inside the object's (filtered) bounds.
  Eigen::Vector3d lo = plan.object_cloud.points_m.front(), hi = lo;
  for (const auto& p : plan.object_cloud.points_m) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3d c = plan.visible_axes.centroid_m;
  EXPECT_TRUE((c.array() >= lo.array()).all() && (c.array() <= hi.array()).all());
  // The round-section centre lies behind the seen surface, by no more than the fitted radius.
  if (plan.round_section_camera) {
    const Eigen::Vector3d t = plan.target_camera.metres;
    const double r = plan.round_section_camera->radius_m;
    EXPECT_TRUE((t.array() >= lo.array() - r).all() && (t.array() <= hi.array() + r).all()) << t.transpose();
    // Further from the camera than the centroid of the piece it was fitted to, never nearer.
    EXPECT_GE(t.z(), plan.body_centroid_camera.metres.z() - 1e-9);
  }
  EXPECT_TRUE(plan.target_world.metres.allFinite());
  if (plan.status == PlanStatus::too_few_points || plan.status == PlanStatus::degenerate_axes) return;
  if (plan.status == PlanStatus::no_contacts) {  // whole scenes can have a hollow centre
    EXPECT_LT(plan.candidates.size(), 2u);
    EXPECT_FALSE(plan.reason.empty());
    return;
  }
  ASSERT_TRUE(plan.contacts) << kPlanStatusNames.name(plan.status) << ": " << plan.reason;
  const ContactPair& pair = *plan.contacts;
  // Contacts are seen points of the object (the default method closes across the line of sight).
  EXPECT_LT(pair.first, plan.object_cloud.size());
  EXPECT_LT(pair.second, plan.object_cloud.size());
  // The width is within what is visible of the object.
  EXPECT_LE(plan.grasp_width_m, (hi - lo).norm() + 1e-9);
  EXPECT_GT(plan.grasp_width_m, 0.0);
  EXPECT_TRUE(std::isfinite(plan.grasp_yaw_deg));
  EXPECT_TRUE(std::isfinite(plan.grasp_yaw_world_rad));
  EXPECT_EQ(plan.status == PlanStatus::too_wide, plan.grasp_width_m > config.grasp.gripper_max_opening_m);
}

TEST(RealDataPlan, EveryRgbdFrame) {
  SWOOP_SKIP_WITHOUT_DATA();
  const PlannerConfig config;
  for (const RealFrameFiles& files : real_rgbd_frames(test::data_dir())) {
    SCOPED_TRACE(files.name);
    const RealFrame frame = load_real_frame(files);
    const GraspPlan plan = GraspPlanner(config, files.intrinsics).plan(frame.depth, frame.mask, frame.color_bgr, {});
    expect_sane_plan(plan, config);
    if (!frame.has_object_mask()) continue;
    EXPECT_EQ(plan.status, PlanStatus::ok) << plan.reason;
    // Contacts drawn back onto the image land inside the mask.
    for (std::size_t i : {plan.contacts->first, plan.contacts->second}) {
      const std::int32_t px = plan.object_cloud.pixel_index[i];
      EXPECT_GT(frame.mask.at<std::uint8_t>(px / files.intrinsics.width_px, px % files.intrinsics.width_px), 0);
    }
  }
}

TEST(RealDataPlan, EveryCloudFile) {
  SWOOP_SKIP_WITHOUT_DATA();
  const PlannerConfig config;
  const GraspPlanner planner(config, d455_color_640x480());
  for (const RealCloudFile& file : real_clouds(test::data_dir())) {
    SCOPED_TRACE(file.name);
    const GraspPlan plan = planner.plan(read_point_cloud(file.path, file.flipped_axes), DronePose{});
    expect_sane_plan(plan, config);
  }
}

// The original's masked object clouds (a bottle and a teddy bear, 1 cm voxels, as its code saved them).
TEST(RealDataPlan, OriginalObjectCloudsGiveUsableGrasps) {
  SWOOP_SKIP_WITHOUT_DATA();
  const GraspPlanner planner({}, d455_color_640x480());
  int planned = 0;
  for (const RealCloudFile& file : real_clouds(test::data_dir())) {
    if (!file.flipped_axes || file.name.find("full") != std::string::npos) continue;
    SCOPED_TRACE(file.name);
    const GraspPlan plan = planner.plan(read_point_cloud(file.path, true), DronePose{});
    EXPECT_EQ(plan.status, PlanStatus::ok) << plan.reason;
    EXPECT_GT(plan.target_camera.metres.z(), 0.3);  // in front of the camera once unflipped
    ++planned;
  }
  EXPECT_EQ(planned, 7);
}

// Our largest axis against Open3D's robust oriented box (the original's choice)
// on the real object clouds: reported, and required to agree on elongated ones.
TEST(RealDataPlan, LargestAxisAgainstOpen3DRobustBox) {
  SWOOP_SKIP_WITHOUT_DATA();
  for (const RealFrameFiles& files : real_masked_frames(test::data_dir())) {
    const RealFrame frame = load_real_frame(files);
    const GraspPlan plan = GraspPlanner({}, files.intrinsics).plan(frame.depth, frame.mask, frame.color_bgr, {});
    const reference::OrientedBox box = reference::robust_oriented_box(plan.object_cloud);
    const double angle_deg =
        std::acos(std::min(1.0, std::abs(plan.visible_axes.largest_axis().dot(box.largest_axis())))) * 180.0 / M_PI;
    const Eigen::Vector3d e = plan.visible_axes.extents_m;
    std::cout << "  " << files.name << ": angle to Open3D's robust-box axis " << angle_deg << " deg; extents "
              << e.transpose() << " m\n";
    if (e[0] > 1.5 * e[1]) {
      EXPECT_LT(angle_deg, 15.0) << files.name;
    }
  }
}

}  // namespace
}  // namespace swoop
