#include "grasp/planner_config_json.h"

#include "grasp/grasp_json.h"
#include "io/json_config.h"
#include "io/json_fields.h"

namespace swoop {

using nlohmann::json;

namespace {

using namespace json_fields;

void read_cloud_section(const json& j, CloudStageConfig& c, const std::string& where) {
  reject_unknown(j, {"min_depth_m", "max_depth_m", "voxel_size_m", "radius_m", "radius_min_neighbours", "filter_order"},
                 where);
  if (j.contains("min_depth_m")) c.depth_range.min_m = number(j, "min_depth_m", where);
  if (j.contains("max_depth_m")) c.depth_range.max_m = number(j, "max_depth_m", where);
  if (j.contains("voxel_size_m")) c.voxel_size_m = number(j, "voxel_size_m", where);
  if (j.contains("radius_m")) c.radius_m = number(j, "radius_m", where);
  if (j.contains("radius_min_neighbours")) c.radius_min_neighbours = integer(j, "radius_min_neighbours", where);
  if (j.contains("filter_order")) c.order = enum_field(j, "filter_order", where, filter_order_from_string);
  if (!(c.depth_range.min_m >= 0.0 && c.depth_range.max_m > c.depth_range.min_m)) {
    fail(where, "need 0 <= min_depth_m < max_depth_m");
  }
  if (!(c.voxel_size_m > 0.0)) fail(where, "voxel_size_m must be positive");
  if (!(c.radius_m > 0.0)) fail(where, "radius_m must be positive");
  if (c.radius_min_neighbours < 1) fail(where, "radius_min_neighbours must be at least 1");
}

void read_grasp_section(const json& j, GraspConfig& g, const std::string& where) {
  reject_unknown(j,
                 {"slab_thickness_m", "gripper_max_opening_m", "min_points", "min_minor_extent_m", "contact_method",
                  "target_estimator", "max_up_disagreement_deg", "body_link_m", "max_centre_beyond_radius_m"},
                 where);
  if (j.contains("slab_thickness_m")) g.slab_thickness_m = number(j, "slab_thickness_m", where);
  if (j.contains("gripper_max_opening_m")) g.gripper_max_opening_m = number(j, "gripper_max_opening_m", where);
  if (j.contains("min_points")) {
    const int n = integer(j, "min_points", where);
    if (n < 1) fail(where, "min_points must be at least 1");
    g.min_points = static_cast<std::size_t>(n);
  }
  if (j.contains("min_minor_extent_m")) g.min_minor_extent_m = number(j, "min_minor_extent_m", where);
  if (j.contains("contact_method")) {
    g.contact_method = enum_field(j, "contact_method", where, contact_method_from_string);
  }
  if (j.contains("target_estimator")) {
    g.target_estimator =
        enum_field(j, "target_estimator", where, [](const std::string& t) { return kTargetEstimatorNames.parse(t); });
  }
  if (j.contains("max_up_disagreement_deg")) {
    g.max_up_disagreement_deg = number(j, "max_up_disagreement_deg", where);
  }
  if (!(g.max_up_disagreement_deg >= 0.0)) fail(where, "max_up_disagreement_deg must be >= 0");
  if (j.contains("body_link_m")) g.body_link_m = number(j, "body_link_m", where);
  if (!(g.body_link_m > 0.0)) fail(where, "body_link_m must be positive");
  if (j.contains("max_centre_beyond_radius_m")) {
    g.max_centre_beyond_radius_m = number(j, "max_centre_beyond_radius_m", where);
  }
  if (!(g.max_centre_beyond_radius_m >= 0.0)) fail(where, "max_centre_beyond_radius_m must be >= 0");
  if (!(g.slab_thickness_m > 0.0)) fail(where, "slab_thickness_m must be positive");
  if (!(g.gripper_max_opening_m > 0.0)) fail(where, "gripper_max_opening_m must be positive");
}

void read_mounting_section(const json& j, CameraMounting& m, const std::string& where) {
  reject_unknown(j, {"axis_map", "rotation_deg", "translation_m", "rotation_convention"}, where);
  if (j.contains("axis_map")) {
    const json& rows = j["axis_map"];
    if (!rows.is_array() || rows.size() != 3) fail(where, "'axis_map' must be 3 rows of 3 numbers");
    for (int r = 0; r < 3; ++r) {
      const auto row = numbers(json{{"row", rows[r]}}, "row", 3, where + ".axis_map");
      for (int c = 0; c < 3; ++c) m.axis_map(r, c) = row[c];
    }
    if ((m.axis_map * m.axis_map.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6) {
      fail(where, "'axis_map' must be orthogonal");
    }
  }
  if (j.contains("rotation_deg")) {
    const Eigen::Vector3d deg = vector3(j, "rotation_deg", where);
    m.rotation = {degrees_to_radians(deg.x()), degrees_to_radians(deg.y()), degrees_to_radians(deg.z())};
  }
  if (j.contains("translation_m")) m.translation_m = vector3(j, "translation_m", where);
  if (j.contains("rotation_convention")) {
    m.convention = enum_field(j, "rotation_convention", where, rotation_convention_from_string);
  }
}

void read_pose_convention_section(const json& j, PoseConvention& p, const std::string& where) {
  reject_unknown(j, {"negate_pitch", "rotation_convention"}, where);
  if (j.contains("negate_pitch")) {
    if (!j["negate_pitch"].is_boolean()) fail(where, "'negate_pitch' must be true or false");
    p.negate_pitch = j["negate_pitch"].get<bool>();
  }
  if (j.contains("rotation_convention")) {
    p.convention = enum_field(j, "rotation_convention", where, rotation_convention_from_string);
  }
}

}  // namespace

PlannerConfig planner_config_from_json(const json& j, const std::string& source) {
  reject_unknown(j, {"cloud", "grasp", "mounting", "pose_convention", "vision"}, source);  // vision: the server's
  PlannerConfig config;
  if (j.contains("cloud")) read_cloud_section(j["cloud"], config.cloud, source + ": cloud");
  if (j.contains("grasp")) read_grasp_section(j["grasp"], config.grasp, source + ": grasp");
  if (j.contains("mounting")) read_mounting_section(j["mounting"], config.mounting, source + ": mounting");
  if (j.contains("pose_convention")) {
    read_pose_convention_section(j["pose_convention"], config.pose_convention, source + ": pose_convention");
  }
  return config;
}

PlannerConfig load_planner_config(const std::string& path) {
  return planner_config_from_json(read_json_file(path), path);
}

json to_json(const PlannerConfig& c) {
  json axis_map = json::array();
  for (int r = 0; r < 3; ++r) axis_map.push_back(json_vector(c.mounting.axis_map.row(r).transpose()));
  const EulerXYZ& rot = c.mounting.rotation;
  return {{"cloud",
           {{"min_depth_m", c.cloud.depth_range.min_m},
            {"max_depth_m", c.cloud.depth_range.max_m},
            {"voxel_size_m", c.cloud.voxel_size_m},
            {"radius_m", c.cloud.radius_m},
            {"radius_min_neighbours", c.cloud.radius_min_neighbours},
            {"filter_order", to_string(c.cloud.order)}}},
          {"grasp",
           {{"slab_thickness_m", c.grasp.slab_thickness_m},
            {"gripper_max_opening_m", c.grasp.gripper_max_opening_m},
            {"min_points", c.grasp.min_points},
            {"min_minor_extent_m", c.grasp.min_minor_extent_m},
            {"contact_method", to_string(c.grasp.contact_method)},
            {"target_estimator", kTargetEstimatorNames.name(c.grasp.target_estimator)},
            {"max_up_disagreement_deg", c.grasp.max_up_disagreement_deg},
            {"body_link_m", c.grasp.body_link_m},
            {"max_centre_beyond_radius_m", c.grasp.max_centre_beyond_radius_m}}},
          {"mounting",
           {{"axis_map", axis_map},
            {"rotation_deg",
             {radians_to_degrees(rot.roll_rad), radians_to_degrees(rot.pitch_rad), radians_to_degrees(rot.yaw_rad)}},
            {"translation_m", json_vector(c.mounting.translation_m)},
            {"rotation_convention", to_string(c.mounting.convention)}}},
          {"pose_convention",
           {{"negate_pitch", c.pose_convention.negate_pitch},
            {"rotation_convention", to_string(c.pose_convention.convention)}}}};
}

}  // namespace swoop
