#include "grasp/grasp_json.h"

#include "geometry/config_values.h"

namespace swoop {

namespace {

// [x, y, z], as the configuration writes its vectors.
nlohmann::json json_vector(const Eigen::Vector3d& v) { return ConfigValue<Eigen::Vector3d>::write(v); }

nlohmann::json contacts_json(const GraspPlan& plan) {
  if (!plan.contacts) return nullptr;
  const ContactPair& c = *plan.contacts;
  nlohmann::json j = {{"camera_m", {json_vector(c.first_m), json_vector(c.second_m)}},
                      {"closing_direction_camera", json_vector(c.closing_direction)}};
  if (plan.contacts_world) {
    j["world_m"] = {json_vector(plan.contacts_world->first.metres), json_vector(plan.contacts_world->second.metres)};
  }
  return j;
}

}  // namespace

nlohmann::json to_json(const PrincipalAxes& axes) {
  return {{"centroid_m", json_vector(axes.centroid_m)},
          {"axes", {json_vector(axes.axes.col(0)), json_vector(axes.axes.col(1)), json_vector(axes.axes.col(2))}},
          {"extents_m", json_vector(axes.extents_m)},
          {"box_center_m", json_vector(axes.box_center_m)}};
}

nlohmann::json to_json(const GraspPlan& plan) {
  nlohmann::json candidates = nlohmann::json::array();
  for (std::size_t i : plan.candidates) candidates.push_back(json_vector(plan.fused_cloud.points_m[i]));
  const StageTimings& t = plan.timings;
  const PointCounts& n = plan.counts;
  return {
      {"status", kPlanStatusNames.name(plan.status)},
      {"reason", plan.reason},
      {"target",
       {{"camera_m", json_vector(plan.target_camera.metres)},
        {"body_m", json_vector(plan.target_body.metres)},
        {"world_m", json_vector(plan.target_world.metres)},
        {"estimator", kTargetEstimatorNames.name(plan.target_estimator)}}},
      {"centre_estimates",
       {{"visible_centroid_world_m", json_vector(plan.visible_centroid_world.metres)},
        {"round_section_world_m",
         plan.round_section_world ? json_vector(plan.round_section_world->metres) : nlohmann::json(nullptr)},
        {"round_section_radius_m",
         plan.round_section_camera ? nlohmann::json(plan.round_section_camera->radius_m) : nlohmann::json(nullptr)},
        {"body_points", plan.body_points},
        {"note", plan.centre_note},
        {"up_source", kUpSourceNames.name(plan.up_source)},
        {"up_disagreement_deg",
         plan.up_disagreement_deg >= 0.0 ? nlohmann::json(plan.up_disagreement_deg) : nlohmann::json(nullptr)}}},
      {"visible_axes", to_json(plan.visible_axes)},
      {"fused_axes", to_json(plan.fused_axes)},
      {"candidates_camera_m", candidates},
      {"contacts", contacts_json(plan)},
      {"grasp_width_m", plan.grasp_width_m},
      {"grasp_yaw_deg", plan.grasp_yaw_deg},
      {"grasp_yaw_world_rad", plan.grasp_yaw_world_rad},
      {"point_counts",
       {{"masked", n.masked},
        {"after_voxel", n.after_voxel},
        {"after_radius", n.after_radius},
        {"fused", n.fused},
        {"candidates", n.candidates}}},
      {"timings_ms",
       {{"deproject", t.deproject_ms},
        {"voxel", t.voxel_ms},
        {"radius", t.radius_ms},
        {"axes", t.axes_ms},
        {"mirror", t.mirror_ms},
        {"slab", t.slab_ms},
        {"contacts", t.contacts_ms},
        {"total", t.total_ms}}},
  };
}

}  // namespace swoop
