#include "grasp/grasp_planner.h"

#include <cmath>
#include <sstream>

#include "cloud/euclidean_clusters.h"
#include "core/enum_names.h"
#include "core/stopwatch.h"
#include "geometry/euler.h"
#include "grasp/mirror.h"
#include "grasp/slab.h"

namespace swoop {

const ConfigTable<GraspConfig>& grasp_fields() {
  static const ConfigTable<GraspConfig> table = [] {
    ConfigTable<GraspConfig> t;
    t.value("slab_thickness_m", "m", "the cutting plane's slab, where the contacts are sought (the paper's)",
            &GraspConfig::slab_thickness_m, Bound::positive)
        .value("gripper_max_opening_m", "m", "wider plans are refused", &GraspConfig::gripper_max_opening_m,
               Bound::positive)
        .value("min_points", "", "fewer filtered points: no plan", &GraspConfig::min_points, Bound::at_least_one)
        .value("min_minor_extent_m", "m", "thinner than this across the largest axis: degenerate, no plan",
               &GraspConfig::min_minor_extent_m, Bound::non_negative)
        .choice("contact_method", kContactMethodNames, "how the contact pair is chosen in the slab",
                &GraspConfig::contact_method)
        .choice("target_estimator", kTargetEstimatorNames, "which centre goes to the bridge",
                &GraspConfig::target_estimator)
        .value("max_up_disagreement_deg", "deg",
               "the round-section fit takes the support plane's up over the pose's when they disagree by more",
               &GraspConfig::max_up_disagreement_deg, Bound::non_negative)
        .value("body_link_m", "m", "the object's main body: points closer than this are joined",
               &GraspConfig::body_link_m, Bound::positive)
        .value("max_centre_beyond_radius_m", "m",
               "a round-section axis further than its radius plus this from the body's centroid is not trusted",
               &GraspConfig::max_centre_beyond_radius_m, Bound::non_negative);
    return t;
  }();
  return table;
}

double original_grasp_yaw_deg(const Eigen::Vector2d& first_px, const Eigen::Vector2d& second_px) {
  const double du = first_px.x() - second_px.x();
  const double dv = std::abs(first_px.y() - second_px.y());
  // atan2(du, dv) equals the original's atan(du / dv) for dv > 0 and stays finite at dv = 0.
  return std::abs(radians_to_degrees(std::atan2(du, dv)) - 90.0);
}

namespace {

std::string format_m(double metres) {
  std::ostringstream s;
  s.precision(3);
  s << std::fixed << metres << " m";
  return s.str();
}

// The object is in front of what a mask leaks onto behind it: of the pieces with at least a fifth of the
// largest one's points, the nearest to the camera (by mean range).
std::size_t nearest_large_piece(const PointCloud& cloud, const EuclideanClusters& pieces) {
  std::vector<double> range_sum(pieces.sizes.size(), 0.0);
  for (std::size_t i = 0; i < cloud.size(); ++i)
    range_sum[static_cast<std::size_t>(pieces.label[i])] += cloud.points_m[i].norm();
  const std::size_t largest = pieces.sizes[pieces.largest()];
  std::size_t best = pieces.largest();
  for (std::size_t p = 0; p < pieces.sizes.size(); ++p) {
    const auto mean = [&](std::size_t q) { return range_sum[q] / static_cast<double>(pieces.sizes[q]); };
    if (5 * pieces.sizes[p] >= largest && mean(p) < mean(best)) best = p;
  }
  return best;
}

}  // namespace

GraspPlanner::GraspPlanner(const PlannerConfig& config, const CameraIntrinsics& intrinsics)
    : config_(config),
      builder_(intrinsics, config.cloud.depth_range),
      T_body_camera_(swoop::body_from_camera(config.mounting)) {}

GraspPlan GraspPlanner::plan(const cv::Mat& depth, const cv::Mat& mask, const cv::Mat& color_bgr, const DronePose& pose,
                             const std::optional<Eigen::Vector3d>& support_up_camera) const {
  Stopwatch total;
  GraspPlan plan =
      plan_filtered(run_cloud_stage(builder_, depth, mask, color_bgr, config_.cloud), pose, support_up_camera);
  plan.timings.total_ms = total.elapsed_ms();
  return plan;
}

GraspPlan GraspPlanner::plan(PointCloud cloud_camera, const DronePose& pose,
                             const std::optional<Eigen::Vector3d>& support_up_camera) const {
  Stopwatch total;
  GraspPlan plan = plan_filtered(filter_cloud(std::move(cloud_camera), config_.cloud), pose, support_up_camera);
  plan.timings.total_ms = total.elapsed_ms();
  return plan;
}

GraspPlan GraspPlanner::plan_filtered(CloudStageResult stage, const DronePose& pose,
                                      const std::optional<Eigen::Vector3d>& support_up_camera) const {
  GraspPlan plan;
  plan.counts = {stage.points_masked, stage.points_after_voxel, stage.points_after_radius, 0, 0};
  plan.timings.deproject_ms = stage.deproject_ms;
  plan.timings.voxel_ms = stage.voxel_ms;
  plan.timings.radius_ms = stage.radius_ms;
  plan.timings.axes_ms = stage.axes_ms;
  plan.object_cloud = std::move(stage.cloud);
  plan.visible_axes = stage.axes;

  const T_world_camera world_from_camera = world_from_body(pose, config_.pose_convention) * T_body_camera_;
  estimate_centre(plan, world_from_camera, support_up_camera);

  const GraspConfig& g = config_.grasp;
  if (plan.object_cloud.size() < g.min_points) {
    plan.status = PlanStatus::too_few_points;
    plan.reason = std::to_string(plan.object_cloud.size()) + " points after filtering, fewer than the " +
                  std::to_string(g.min_points) + " required";
    return plan;
  }
  if (plan.visible_axes.extents_m[1] < g.min_minor_extent_m) {
    plan.status = PlanStatus::degenerate_axes;
    plan.reason = "the cloud is only " + format_m(plan.visible_axes.extents_m[1]) +
                  " across its largest axis: no orientation can be estimated";
    return plan;
  }
  plan_contacts(plan, world_from_camera);
  return plan;
}

void GraspPlanner::estimate_centre(GraspPlan& plan, const T_world_camera& world_from_camera,
                                   const std::optional<Eigen::Vector3d>& support_up_camera) const {
  const Position<CameraFrame> centroid{plan.visible_axes.centroid_m};
  plan.visible_centroid_world = world_from_camera * centroid;
  // Standing objects: their axis is the vertical, seen from the camera: the pose's, or the support's normal when
  // the two disagree (the frame is the better witness of where the object stands).
  Eigen::Vector3d up_camera = world_from_camera.inverse().rotate(Eigen::Vector3d::UnitZ());
  if (support_up_camera) {
    plan.up_disagreement_deg =
        radians_to_degrees(std::acos(std::clamp(up_camera.dot(support_up_camera->normalized()), -1.0, 1.0)));
    if (plan.up_disagreement_deg > config_.grasp.max_up_disagreement_deg) {
      up_camera = support_up_camera->normalized();
      plan.up_source = UpSource::support_plane;
    }
  }
  plan.round_section_camera = fit_main_body(plan, up_camera);
  if (plan.round_section_camera) {
    plan.round_section_world = world_from_camera * Position<CameraFrame>{plan.round_section_camera->centre_m};
  }
  const bool wanted = config_.grasp.target_estimator == TargetEstimator::round_section;
  const bool round = wanted && plan.round_section_camera;
  plan.target_estimator = round ? TargetEstimator::round_section : TargetEstimator::visible_centroid;
  // Without a trusted fit, the centroid of what was seen of the object's main body (the paper's centroid when
  // the round section is not asked for).
  plan.target_camera = round                            ? Position<CameraFrame>{plan.round_section_camera->centre_m}
                       : wanted && plan.body_points > 0 ? plan.body_centroid_camera
                                                        : centroid;
  plan.target_body = T_body_camera_ * plan.target_camera;
  plan.target_world = world_from_camera * plan.target_camera;
}

// The round-section fit on the object's main body: a mask that leaks onto the background behind gives a cloud
// in pieces, and only the largest is the object. A fit that lands further from that body's centroid than its
// own radius (plus a margin) is not trusted: the body's centroid is sent instead, with the reason.
std::optional<RoundSectionFit> GraspPlanner::fit_main_body(GraspPlan& plan, const Eigen::Vector3d& up_camera) const {
  const GraspConfig& g = config_.grasp;
  if (plan.object_cloud.empty()) return std::nullopt;
  const EuclideanClusters pieces = euclidean_clusters(plan.object_cloud, g.body_link_m);
  const std::size_t main = nearest_large_piece(plan.object_cloud, pieces);
  const PointCloud body =
      pieces.sizes.size() == 1 ? plan.object_cloud : cluster_points(plan.object_cloud, pieces, main);
  plan.body_points = body.size();
  plan.body_centroid_camera = Position<CameraFrame>{centroid(body)};
  std::optional<RoundSectionFit> fit = fit_round_section(body, up_camera);
  if (!fit) return fit;
  Eigen::Vector3d off = fit->centre_m - plan.body_centroid_camera.metres;
  off -= off.dot(up_camera) * up_camera;
  if (off.norm() > fit->radius_m + g.max_centre_beyond_radius_m) {
    plan.centre_note = "round section " + format_m(off.norm()) + " from the body's centroid, beyond its radius " +
                       format_m(fit->radius_m) + ": the centroid is sent";
    return std::nullopt;
  }
  return fit;
}

void GraspPlanner::plan_contacts(GraspPlan& plan, const T_world_camera& world_from_camera) const {
  const GraspConfig& g = config_.grasp;
  Stopwatch mirror_watch;
  plan.fused_cloud =
      fuse_with_half_turn(plan.object_cloud, plan.visible_axes.centroid_m, plan.visible_axes.largest_axis());
  plan.fused_axes = principal_axes(plan.fused_cloud);
  plan.counts.fused = plan.fused_cloud.size();
  plan.timings.mirror_ms = mirror_watch.elapsed_ms();

  Stopwatch slab_watch;
  const Slab slab{plan.fused_axes.centroid_m, plan.fused_axes.largest_axis(), g.slab_thickness_m};
  plan.candidates = points_in_slab(plan.fused_cloud, slab);
  plan.counts.candidates = plan.candidates.size();
  plan.timings.slab_ms = slab_watch.elapsed_ms();

  Stopwatch contacts_watch;
  if (g.contact_method == ContactMethod::original_farthest_pair) {
    plan.contacts = contacts_original_farthest_pair(plan.fused_cloud, plan.candidates);
  } else {
    const bool across = g.contact_method == ContactMethod::across_line_of_sight;
    const ClosingAxis axis = line_of_sight_closing_axis(plan.fused_axes, across);
    // Across the line of sight both fingers land on the seen side, so only seen points are trusted there.
    const std::vector<std::size_t> seen = seen_candidates(plan.candidates, plan.object_cloud.size());
    plan.contacts = contacts_along_axis(plan.fused_cloud, across && seen.size() >= 2 ? seen : plan.candidates, axis);
  }
  plan.timings.contacts_ms = contacts_watch.elapsed_ms();
  if (!plan.contacts) {
    plan.status = PlanStatus::no_contacts;
    plan.reason = std::to_string(plan.candidates.size()) + " candidate points in the " + format_m(g.slab_thickness_m) +
                  " slab: no contact pair";
    return;
  }

  const ContactPair& c = *plan.contacts;
  plan.grasp_width_m = c.width_m;
  plan.contacts_world = WorldContacts{world_from_camera * Position<CameraFrame>{c.first_m},
                                      world_from_camera * Position<CameraFrame>{c.second_m}};
  if (c.first_m.z() > 0.0 && c.second_m.z() > 0.0) {  // behind the camera there is no pixel to measure
    plan.grasp_yaw_deg = original_grasp_yaw_deg(project(intrinsics(), c.first_m), project(intrinsics(), c.second_m));
  }
  const Eigen::Vector3d closing_world = world_from_camera.rotate(c.closing_direction);
  plan.grasp_yaw_world_rad = std::atan2(closing_world.y(), closing_world.x());
  if (c.width_m > g.gripper_max_opening_m) {
    plan.status = PlanStatus::too_wide;
    plan.reason =
        "grasp width " + format_m(c.width_m) + " exceeds the gripper opening of " + format_m(g.gripper_max_opening_m);
    return;
  }
  plan.status = PlanStatus::ok;
}

}  // namespace swoop
