#pragma once
// The perception core: masked RGB-D frame (or object cloud) + drone pose ->
// filtered cloud -> the paper's four grasp steps -> contacts -> world target.

#include <opencv2/core.hpp>

#include "cloud/cloud_pipeline.h"
#include "core/config_table.h"
#include "geometry/camera_intrinsics.h"
#include "geometry/mounting.h"
#include "grasp/grasp_plan.h"

namespace swoop {

struct GraspConfig {
  double slab_thickness_m = 0.025;      // the paper's cutting plane
  double gripper_max_opening_m = 0.20;  // wider plans are refused
  std::size_t min_points = 10;          // fewer filtered points: no plan
  double min_minor_extent_m = 0.002;    // thinner than this across the largest axis: degenerate
  ContactMethod contact_method = ContactMethod::across_line_of_sight;
  TargetEstimator target_estimator = TargetEstimator::round_section;  // which centre goes to the bridge
  // The round-section fit's "up": the drone pose's, unless the frame's support plane (when found) is tilted
  // from it by more than this: a camera not on the drone (top-down, on an arm) or a pose that is off.
  double max_up_disagreement_deg = 5.0;
  // The object's main body for the round-section fit: points closer than this joined (the radius filter's reach).
  double body_link_m = 0.05;
  // A fit whose axis lies further than its radius plus this from the body's centroid (across the vertical) is
  // not trusted.
  double max_centre_beyond_radius_m = 0.02;
};

// The "grasp" section of the configuration.
const ConfigTable<GraspConfig>& grasp_fields();

struct PlannerConfig {
  CloudStageConfig cloud;
  GraspConfig grasp;
  CameraMounting mounting;
  PoseConvention pose_convention;
};

class GraspPlanner {
 public:
  // Throws std::invalid_argument / swoop::Error for invalid intrinsics or parameters.
  GraspPlanner(const PlannerConfig& config, const CameraIntrinsics& intrinsics);

  // Throws swoop::Error for bad frames (size_mismatch, empty_mask, no_valid_depth, ...). support_up_camera: the
  // normal of the plane the object stands on (unit, camera frame), when the segmenter found it.
  GraspPlan plan(const cv::Mat& depth, const cv::Mat& mask, const cv::Mat& color_bgr, const DronePose& pose,
                 const std::optional<Eigen::Vector3d>& support_up_camera = std::nullopt) const;
  // An object cloud in the camera frame, already segmented (not yet filtered).
  GraspPlan plan(PointCloud cloud_camera, const DronePose& pose,
                 const std::optional<Eigen::Vector3d>& support_up_camera = std::nullopt) const;

  const PlannerConfig& config() const { return config_; }
  const CameraIntrinsics& intrinsics() const { return builder_.intrinsics(); }
  const T_body_camera& body_from_camera() const { return T_body_camera_; }

 private:
  GraspPlan plan_filtered(CloudStageResult stage, const DronePose& pose,
                          const std::optional<Eigen::Vector3d>& support_up_camera) const;
  void estimate_centre(GraspPlan& plan, const T_world_camera& world_from_camera,
                       const std::optional<Eigen::Vector3d>& support_up_camera) const;
  void plan_contacts(GraspPlan& plan, const T_world_camera& world_from_camera) const;
  std::optional<RoundSectionFit> fit_main_body(GraspPlan& plan, const Eigen::Vector3d& up_camera) const;

  PlannerConfig config_;
  MaskedCloudBuilder builder_;
  T_body_camera T_body_camera_;
};

// The original's grasp yaw in degrees from the contacts' pixels: |atan(du/|dv|) - 90 deg|.
double original_grasp_yaw_deg(const Eigen::Vector2d& first_px, const Eigen::Vector2d& second_px);

}  // namespace swoop
