#pragma once
// The one result type of the perception core.

#include <optional>
#include <string>

#include "cloud/principal_axes.h"
#include "core/enum_names.h"
#include "geometry/frames.h"
#include "grasp/centre_estimate.h"
#include "grasp/contact_pair.h"

namespace swoop {

enum class PlanStatus {
  ok,
  too_few_points,   // the filtered cloud is smaller than the configured minimum
  degenerate_axes,  // the cloud is (nearly) a line or a point: no pose
  no_contacts,      // fewer than two candidates in the slab
  too_wide,         // the contacts are further apart than the gripper opens
};

inline constexpr EnumNames<PlanStatus, 5> kPlanStatusNames{{{{PlanStatus::ok, "ok"},
                                                             {PlanStatus::too_few_points, "too_few_points"},
                                                             {PlanStatus::degenerate_axes, "degenerate_axes"},
                                                             {PlanStatus::no_contacts, "no_contacts"},
                                                             {PlanStatus::too_wide, "too_wide"}}},
                                                           "plan status"};

// Where the round-section fit took "up" from.
enum class UpSource { pose, support_plane };
inline constexpr EnumNames<UpSource, 2> kUpSourceNames{
    {{{UpSource::pose, "pose"}, {UpSource::support_plane, "support_plane"}}}, "up source"};

struct StageTimings {
  double deproject_ms = 0.0;
  double voxel_ms = 0.0;
  double radius_ms = 0.0;
  double axes_ms = 0.0;
  double mirror_ms = 0.0;
  double slab_ms = 0.0;
  double contacts_ms = 0.0;
  double total_ms = 0.0;
};

struct PointCounts {
  std::size_t masked = 0;
  std::size_t after_voxel = 0;
  std::size_t after_radius = 0;
  std::size_t fused = 0;
  std::size_t candidates = 0;
};

struct WorldContacts {
  Position<WorldFrame> first;
  Position<WorldFrame> second;
};

struct GraspPlan {
  PlanStatus status = PlanStatus::too_few_points;
  std::string reason;  // why the plan is unusable; empty when ok

  // The object centre estimate sent on: the one GraspConfig::target_estimator names (the visible centroid,
  // as the original sends it, when the round-section fit is asked for but could not be made).
  Position<CameraFrame> target_camera;
  Position<BodyFrame> target_body;
  Position<WorldFrame> target_world;
  TargetEstimator target_estimator = TargetEstimator::visible_centroid;  // the one that target_* holds

  // Both estimates, whichever is sent: the centroid of the visible surface (the paper's) and the centre of a
  // round cross-section about the vertical fitted to that surface (centre_estimate.h).
  Position<WorldFrame> visible_centroid_world;
  std::optional<RoundSectionFit> round_section_camera;
  std::optional<Position<WorldFrame>> round_section_world;
  // The largest piece of the object cloud (its main body), where the round section is fitted, and why the fit
  // was not trusted when it was not.
  std::size_t body_points = 0;
  Position<CameraFrame> body_centroid_camera;
  std::string centre_note;
  UpSource up_source = UpSource::pose;
  double up_disagreement_deg = -1.0;  // between the pose's up and the support plane's normal; -1: no plane given

  PrincipalAxes visible_axes;  // of the filtered visible cloud (camera frame)
  PrincipalAxes fused_axes;    // of the cloud fused with its half-turn copy (camera frame)

  PointCloud object_cloud;              // filtered visible surface, camera frame
  PointCloud fused_cloud;               // object_cloud followed by its half-turn copy
  std::vector<std::size_t> candidates;  // indices into fused_cloud

  std::optional<ContactPair> contacts;  // camera frame, indices into fused_cloud
  std::optional<WorldContacts> contacts_world;
  double grasp_width_m = 0.0;
  double grasp_yaw_deg = 0.0;        // the original's image-based yaw, as sent to the bridge
  double grasp_yaw_world_rad = 0.0;  // heading of the closing direction in the world x-y plane

  PointCounts counts;
  StageTimings timings;

  bool usable() const { return status == PlanStatus::ok; }
};

}  // namespace swoop
