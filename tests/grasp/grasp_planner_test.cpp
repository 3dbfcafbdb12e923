#include "grasp/grasp_planner.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include "grasp/grasp_json.h"
#include "reference/open3d_reference.h"
#include "sim/synthetic_scene.h"

namespace swoop {
namespace {

const SyntheticFrame& bottle_frame() {
  static const SyntheticFrame frame = [] {
    SyntheticSceneConfig config;
    config.depth_noise_m = 0.001;
    return render_bottle_scene(config);
  }();
  return frame;
}

GraspPlan plan_bottle(const PlannerConfig& config = {}) {
  const SyntheticFrame& f = bottle_frame();
  return GraspPlanner(config, f.intrinsics).plan(f.depth, f.mask, f.color_bgr, f.pose);
}

double distance_to_axis_xy(const Eigen::Vector3d& p, const Eigen::Vector3d& axis_point) {
  return (p.head<2>() - axis_point.head<2>()).norm();
}

TEST(GraspPlanner, SyntheticBottleIsLocalisedAndGraspedAcrossItsWidth) {
  const GraspPlan plan = plan_bottle();
  ASSERT_EQ(plan.status, PlanStatus::ok) << plan.reason;
  const SyntheticFrame& f = bottle_frame();
  const Eigen::Vector3d truth = f.bottle_center_world.metres;
  const double r = 0.035;
  // The visible-surface centroid sits in front of the axis, by about 2r/pi for a cylinder.
  EXPECT_LT(distance_to_axis_xy(plan.target_world.metres, truth), r);
  EXPECT_NEAR(plan.target_world.metres.z(), truth.z(), 0.03);
  EXPECT_NEAR(plan.grasp_width_m, 2 * r, 0.006);
  ASSERT_TRUE(plan.contacts_world);
  for (const auto& c : {plan.contacts_world->first.metres, plan.contacts_world->second.metres}) {
    EXPECT_NEAR(distance_to_axis_xy(c, truth), r, 0.006);  // on the bottle's surface
    EXPECT_GT(c.z(), 0.0);
    EXPECT_LT(c.z(), 0.22);
  }
  // The largest axis is the bottle's: vertical in the world.
  const T_world_camera T_world_cam = world_from_camera(f.pose, CameraMounting{}, PoseConvention{});
  EXPECT_GT(std::abs(T_world_cam.rotate(plan.visible_axes.largest_axis()).z()), std::cos(0.1));
  EXPECT_TRUE(std::isfinite(plan.grasp_yaw_deg));
  EXPECT_TRUE(std::isfinite(plan.grasp_yaw_world_rad));
  EXPECT_EQ(plan.counts.fused, 2 * plan.counts.after_radius);
  EXPECT_GT(plan.counts.candidates, 10u);
}

TEST(GraspPlanner, TheThreeContactMethodsAgreeOnTheTarget) {
  PlannerConfig config;
  const GraspPlan across = plan_bottle(config);
  config.grasp.contact_method = ContactMethod::along_line_of_sight;
  const GraspPlan along = plan_bottle(config);
  config.grasp.contact_method = ContactMethod::original_farthest_pair;
  const GraspPlan original = plan_bottle(config);
  EXPECT_EQ(across.target_world.metres, along.target_world.metres);
  EXPECT_EQ(across.target_world.metres, original.target_world.metres);
  // Along the line of sight the half-turn copy pivots on the biased centroid: the width shrinks.
  EXPECT_LT(along.grasp_width_m, across.grasp_width_m);
  EXPECT_EQ(original.status, PlanStatus::ok);
}

// A mask leaking over the bottle's top onto the floor far behind it (more pixels than the bottle): the round
// section is fitted to the near piece, the bottle, and lands where it does on the clean mask.
TEST(GraspPlanner, AMaskLeakingOntoTheFloorBehindDoesNotMoveTheTarget) {
  const SyntheticFrame& f = bottle_frame();
  const GraspPlanner planner({}, f.intrinsics);
  const GraspPlan clean = planner.plan(f.depth, f.mask, f.color_bgr, f.pose);
  const cv::Rect bottle = cv::boundingRect(f.mask);
  cv::Mat leaky = f.mask.clone();
  leaky(cv::Rect(bottle.x - bottle.width, bottle.y - bottle.height / 2, 3 * bottle.width, bottle.height / 2) &
        cv::Rect(0, 0, f.mask.cols, f.mask.rows))
      .setTo(255);
  ASSERT_GT(cv::countNonZero(leaky), 1.5 * cv::countNonZero(f.mask));
  const GraspPlan leaked = planner.plan(f.depth, leaky, f.color_bgr, f.pose);
  ASSERT_EQ(leaked.target_estimator, TargetEstimator::round_section) << leaked.centre_note;
  EXPECT_LT((leaked.target_world.metres - clean.target_world.metres).norm(), 0.005);
  EXPECT_LT(leaked.body_points, leaked.object_cloud.size());
  // The paper's centroid follows the leak.
  EXPECT_GT((leaked.visible_centroid_world.metres - clean.visible_centroid_world.metres).norm(), 0.1);
}

TEST(GraspPlanner, TooFewPointsIsReportedWithAReason) {
  PointCloud cloud;
  cloud.points_m = {{0, 0, 1}, {0.01, 0, 1}};
  const GraspPlan plan = GraspPlanner({}, d455_color_640x480()).plan(cloud, DronePose{});
  EXPECT_EQ(plan.status, PlanStatus::too_few_points);
  EXPECT_NE(plan.reason.find("fewer than"), std::string::npos);
  EXPECT_FALSE(plan.usable());
}

TEST(GraspPlanner, CollinearCloudHasDegenerateAxes) {
  PointCloud cloud;
  for (int i = 0; i < 200; ++i) cloud.points_m.emplace_back(0.001 * i, 0.0, 1.0);
  PlannerConfig config;
  config.cloud.radius_min_neighbours = 1;
  config.cloud.voxel_size_m = 0.0005;
  const GraspPlan plan = GraspPlanner(config, d455_color_640x480()).plan(cloud, DronePose{});
  EXPECT_EQ(plan.status, PlanStatus::degenerate_axes) << plan.reason;
}

TEST(GraspPlanner, WiderThanTheGripperIsRefused) {
  PlannerConfig config;
  config.grasp.gripper_max_opening_m = 0.03;
  const GraspPlan plan = plan_bottle(config);
  EXPECT_EQ(plan.status, PlanStatus::too_wide);
  EXPECT_NE(plan.reason.find("exceeds"), std::string::npos);
  EXPECT_GT(plan.grasp_width_m, 0.03);
}

TEST(GraspPlanner, EmptySlabHasNoContacts) {
  PlannerConfig config;
  config.grasp.slab_thickness_m = 1e-9;
  const GraspPlan plan = plan_bottle(config);
  EXPECT_EQ(plan.status, PlanStatus::no_contacts) << plan.reason;
}

TEST(GraspPlanner, PoseMovesTheWorldTargetOnly) {
  const SyntheticFrame& f = bottle_frame();
  const GraspPlanner planner({}, f.intrinsics);
  DronePose moved = f.pose;
  moved.position_m += Eigen::Vector3d(1.0, -2.0, 0.5);
  const GraspPlan a = planner.plan(f.depth, f.mask, f.color_bgr, f.pose);
  const GraspPlan b = planner.plan(f.depth, f.mask, f.color_bgr, moved);
  EXPECT_EQ(a.target_camera.metres, b.target_camera.metres);
  EXPECT_EQ(a.target_body.metres, b.target_body.metres);
  EXPECT_NEAR((b.target_world.metres - a.target_world.metres - Eigen::Vector3d(1.0, -2.0, 0.5)).norm(), 0.0, 1e-12);
}

TEST(GraspPlanner, JsonCarriesEveryPartOfThePlan) {
  const nlohmann::json j = to_json(plan_bottle());
  EXPECT_EQ(j["status"], "ok");
  for (const char* key : {"target", "visible_axes", "fused_axes", "candidates_camera_m", "contacts", "grasp_width_m",
                          "grasp_yaw_deg", "grasp_yaw_world_rad", "point_counts", "timings_ms"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  for (const char* frame : {"camera_m", "body_m", "world_m"}) EXPECT_EQ(j["target"][frame].size(), 3u);
  EXPECT_EQ(j["candidates_camera_m"].size(), j["point_counts"]["candidates"].get<std::size_t>());
  EXPECT_GT(j["timings_ms"]["total"].get<double>(), 0.0);
}

// Our largest axis (PCA, longest extent) against the original's source, Open3D's
// robust oriented bounding box: the same axis for an elongated object.
TEST(GraspPlanner, LargestAxisAgreesWithOpen3DRobustBoxOnTheBottle) {
  const GraspPlan plan = plan_bottle();
  const reference::OrientedBox box = reference::robust_oriented_box(plan.object_cloud);
  const double cos_angle = std::abs(plan.visible_axes.largest_axis().dot(box.largest_axis()));
  EXPECT_GT(cos_angle, std::cos(10.0 * M_PI / 180.0));
}

}  // namespace
}  // namespace swoop
