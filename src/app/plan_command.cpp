// `swoop plan`: one frame (or object cloud) in, one grasp plan out as JSON.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "app/command_list.h"
#include "app/commands.h"
#include "app/segmenter_options.h"
#include "core/error.h"
#include "grasp/grasp_json.h"
#include "io/cloud_io.h"
#include "io/image_io.h"
#include "io/json_config.h"
#include "segmentation/segmenter.h"
#include "segmentation/target_rules.h"
#include "vision/overlay.h"
#include "vision/vision_config.h"

namespace swoop::app {

namespace {

struct PlanOptions {
  std::string color, depth, mask, intrinsics, cloud, pose, output, save_cloud, save_overlay, save_masks;
  ConfigOptions config;
  std::vector<double> pose_values;
  bool flipped = false;
};

DronePose pose_from(const PlanOptions& o) {
  if (!o.pose.empty()) return load_pose(o.pose);
  DronePose pose;
  if (!o.pose_values.empty()) {
    const auto& v = o.pose_values;
    pose.position_m = {v[0], v[1], v[2]};
    pose.attitude = {v[3], v[4], v[5]};
  }
  return pose;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out || !(out << text << "\n")) throw Error(ErrorCode::unreadable_file, path + ": cannot write");
}

// Each instance's mask as DIR/instance_<index>_<class>.png; the file names, in order.
std::vector<std::string> save_masks(const std::string& dir, const std::vector<Instance>& instances) {
  std::filesystem::create_directories(dir);
  std::vector<std::string> files;
  for (std::size_t i = 0; i < instances.size(); ++i) {
    std::string name = instances[i].class_name;
    std::replace(name.begin(), name.end(), ' ', '_');
    files.push_back((std::filesystem::path(dir) / ("instance_" + std::to_string(i) + "_" + name + ".png")).string());
    write_image(files.back(), instances[i].mask);
  }
  return files;
}

nlohmann::json box_json(const cv::Rect& b) { return {b.x, b.y, b.width, b.height}; }

// Every instance, what the depth says of it, and why it was or was not the target.
nlohmann::json to_json(const std::vector<Instance>& instances, std::optional<std::size_t> target,
                       const TargetSelection& selection, const std::vector<std::string>& mask_files) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t n = 0; n < instances.size(); ++n) {
    const Instance& i = instances[n];
    nlohmann::json entry = {{"class_name", i.class_name},
                            {"score", i.score},
                            {"box_px", box_json(i.box_px)},
                            {"pixels", cv::countNonZero(i.mask)},
                            {"median_depth_m", i.median_depth_m},
                            {"plannable", i.plannable()},
                            {"target", target == n}};
    if (!i.plannable()) entry["mask_problem"] = i.mask_problem;
    if (i.detection_box_px) entry["detection_box_px"] = box_json(*i.detection_box_px);
    if (i.measures.measured) {
      entry["extent_m"] = i.measures.extent_m;
      entry["support_share"] = i.measures.support_share;
    }
    if (!selection.class_name.empty() && i.class_name != selection.class_name) {
      entry["not_target_because"] = "not a " + selection.class_name;
    } else if (target != n) {
      const std::string refusal = target_refusal(i, selection.class_name, selection.rules);
      entry["not_target_because"] =
          refusal.empty() ? kTargetPolicyNames.name(selection.policy) + " chose another" : refusal;
    }
    if (!mask_files.empty()) entry["mask_file"] = mask_files[n];
    list.push_back(entry);
  }
  return {{"instances", list}, {"target_index", target ? nlohmann::json(*target) : nlohmann::json()}};
}

// One frame: masks auto are prompted where the model runs and there is colour to prompt.
std::vector<Instance> run_segmenter(const SwoopConfig& config, const CameraIntrinsics& intrinsics, const cv::Mat& depth,
                                    const cv::Mat& color, nlohmann::json& report) {
  SegmenterConfig segmenter = segmenter_config(config);
  if (segmenter.kind != SegmenterKind::geometric && color.empty()) {
    throw Error(ErrorCode::invalid_argument, "--segment " + kSegmenterNames.name(segmenter.kind) + " needs --color");
  }
  std::string masks = "masks " + kInstanceMasksNames.name(segmenter.masks);
  if (segmenter.masks == InstanceMasks::automatic && color.empty()) {
    segmenter.masks = InstanceMasks::depth;
    masks = "masks from depth: no --color to prompt the mask model with";
  }
  segmenter = with_masks_for_one_frame(segmenter, masks);
  const std::unique_ptr<Segmenter> s = make_segmenter(segmenter);
  report["masks"] = masks;
  if (const std::string engine = s->engine_summary(); !engine.empty()) report["engine"] = engine;
  return s->segment(color, depth, intrinsics);
}

// The target among the chosen segmenter's instances, and a report of every instance it found.
const Instance& segment_target(const PlanOptions& o, const SwoopConfig& config, const CameraIntrinsics& intrinsics,
                               const cv::Mat& depth, const cv::Mat& color, std::vector<Instance>& instances,
                               nlohmann::json& report) {
  nlohmann::json about;
  instances = run_segmenter(config, intrinsics, depth, color, about);
  const std::string& target_class = config.target.class_name;
  const std::string backend = kSegmenterNames.name(config.segmentation.kind);
  const auto target = select_target(instances, target_class, config.target.policy, config.target.rules);
  const std::vector<std::string> mask_files =
      o.save_masks.empty() ? std::vector<std::string>{} : save_masks(o.save_masks, instances);
  if (!target) {
    throw Error(ErrorCode::empty_mask, o.depth + ": the " + backend + " segmenter found no " +
                                           (target_class.empty() ? "object" : target_class) +
                                           refusal_note(instances, target_class, config.target.rules));
  }
  report = to_json(instances, target, config.target, mask_files);
  report["target_reason"] = kTargetPolicyNames.name(config.target.policy) + " among the instances the target rules " +
                            "allow" + (target_class.empty() ? "" : " of class '" + target_class + "'");
  report["backend"] = backend;
  report.update(about);
  return instances[*target];
}

void run_plan(const PlanOptions& o) {
  const SwoopConfig config = o.config.load();
  const DronePose pose = pose_from(o);
  const CameraIntrinsics intrinsics = o.intrinsics.empty() ? d455_color_640x480() : load_intrinsics(o.intrinsics);
  const GraspPlanner planner(config.planner, intrinsics);

  GraspPlan plan;
  cv::Mat color, depth, mask;
  std::vector<Instance> instances;
  nlohmann::json segmentation;
  if (!o.cloud.empty()) {
    if (!o.save_overlay.empty()) {
      throw Error(ErrorCode::invalid_argument, "--save-overlay needs an RGB-D input, not --cloud");
    }
    plan = planner.plan(read_point_cloud(o.cloud, o.flipped), pose);
  } else {
    if (o.depth.empty() || (o.mask.empty() == !o.config.gives("segmentation.segmenter")) || o.intrinsics.empty()) {
      throw Error(ErrorCode::invalid_argument,
                  "give --cloud FILE, or --depth, --intrinsics and one of --mask or --segment (and --color)");
    }
    depth = read_depth_image(o.depth);
    if (!o.color.empty()) color = read_color_image(o.color);
    std::optional<Eigen::Vector3d> support_up;
    if (o.mask.empty()) {
      const Instance& target = segment_target(o, config, intrinsics, depth, color, instances, segmentation);
      mask = target.mask;
      support_up = target.support_up_camera;
    } else {
      mask = read_mask_image(o.mask);
    }
    plan = planner.plan(depth, mask, color, pose, support_up);
  }

  nlohmann::json result = to_json(plan);
  if (!segmentation.is_null()) result["segmentation"] = segmentation;
  const std::string text = result.dump(2);
  if (o.output.empty()) {
    std::cout << text << std::endl;
  } else {
    write_text(o.output, text);
  }
  if (!o.save_cloud.empty()) write_point_cloud(o.save_cloud, annotated_cloud(plan));
  if (!o.save_overlay.empty())
    write_image(o.save_overlay, draw_overlay(color, depth, mask, plan, intrinsics, instances));
}

}  // namespace

void add_plan_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand("plan", std::string(summary_of("plan")));
  cmd->add_option("--color", options->color, "colour image (8-bit, BGR/RGB PNG or JPEG)");
  cmd->add_option("--depth", options->depth, "depth image (16-bit PNG, units of the depth scale)");
  cmd->add_option("--mask", options->mask, "object mask (non-zero on the object)");
  cmd->add_option("--intrinsics", options->intrinsics,
                  "camera intrinsics JSON (Open3D layout or named fields); default: the D455 of the original");
  add_segmenter_options(cmd, options->config,
                        "find the object instead of reading --mask: geometric, yolox, maskrcnn or yoloseg");
  cmd->add_option("--cloud", options->cloud, "object cloud (PCD/PLY) in the camera frame instead of an RGB-D frame");
  cmd->add_flag("--flipped", options->flipped, "the cloud was saved by the original code with every axis negated");
  auto* pose_file = cmd->add_option("--pose", options->pose, "drone pose JSON {x,y,z,roll,pitch,yaw} (m, rad)");
  cmd->add_option("--pose-values", options->pose_values, "drone pose as x y z roll pitch yaw (m, rad)")
      ->expected(6)
      ->excludes(pose_file);
  add_config_options(cmd, options->config, "configuration JSON (swoop config --defaults; config/default.json)");
  cmd->add_option("--output,-o", options->output, "write the plan JSON here instead of stdout");
  cmd->add_option("--save-cloud", options->save_cloud,
                  "write the fused cloud with candidates and contacts coloured (PLY)");
  cmd->add_option("--save-overlay", options->save_overlay, "write the plan drawn on the image (PNG)");
  cmd->add_option("--save-masks", options->save_masks,
                  "with --segment: write each instance's mask into this folder (PNG), named in the plan JSON");
  cmd->callback([options, &exit_code] { exit_code = run_reporting_errors("plan", [&] { run_plan(*options); }); });
}

}  // namespace swoop::app
