// `swoop demo`: the whole perception core on a built-in synthetic D455 frame.

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "app/command_list.h"
#include "app/commands.h"
#include "grasp/grasp_json.h"
#include "grasp/grasp_planner.h"
#include "io/cloud_io.h"
#include "io/image_io.h"
#include "segmentation/geometric_segmenter.h"
#include "segmentation/target_rules.h"
#include "sim/synthetic_scene.h"
#include "vision/overlay.h"

namespace swoop::app {

namespace {

struct DemoOptions {
  std::string out_dir = "swoop_demo_output";
  double distance_m = 1.2;
  double depth_noise_m = 0.001;
  bool quiet_json = false;
};

void print_vector(const char* label, const Eigen::Vector3d& v) {
  std::cout << "  " << std::left << std::setw(26) << label << std::right << std::fixed << std::setprecision(4)
            << std::setw(9) << v.x() << std::setw(9) << v.y() << std::setw(9) << v.z() << "  m\n";
}

// The same frame without the rendered mask: the geometric segmenter finds the bottle.
void print_segmented_plan(const SyntheticFrame& frame, const GraspPlanner& planner) {
  const auto instances = GeometricSegmenter(frame.intrinsics).segment(frame.depth);
  const auto target = select_target(instances, "", TargetPolicy::highest_score);
  if (!target) {
    std::cout << "  geometric segmenter       found no object\n";
    return;
  }
  const cv::Mat& mask = instances[*target].mask;
  const double iou = mask_iou(mask, frame.mask);
  const GraspPlan plan = planner.plan(frame.depth, mask, frame.color_bgr, frame.pose);
  std::cout << "  geometric segmenter       " << instances.size() << " instance(s), IoU with the truth "
            << std::setprecision(3) << iou << ", plan " << kPlanStatusNames.name(plan.status) << "\n";
  print_vector("  error on its mask", plan.target_world.metres - frame.bottle_center_world.metres);
}

void run_demo(const DemoOptions& o) {
  SyntheticSceneConfig scene;
  scene.horizontal_distance_m = o.distance_m;
  scene.depth_noise_m = o.depth_noise_m;
  const SyntheticFrame frame = render_bottle_scene(scene);
  const PlannerConfig config;
  const GraspPlanner planner(config, frame.intrinsics);
  const GraspPlan plan = planner.plan(frame.depth, frame.mask, frame.color_bgr, frame.pose);

  std::filesystem::create_directories(o.out_dir);
  const std::string base = (std::filesystem::path(o.out_dir) / "demo").string();
  write_image(base + "_color.png", frame.color_bgr);
  write_image(base + "_depth.png", frame.depth);
  write_image(base + "_mask.png", frame.mask);
  write_image(base + "_overlay.png", draw_overlay(frame.color_bgr, frame.depth, frame.mask, plan, frame.intrinsics));
  write_point_cloud(base + "_cloud.ply", annotated_cloud(plan));
  std::ofstream(base + "_plan.json") << to_json(plan).dump(2) << "\n";

  std::cout << "swoop demo: synthetic D455 frame, bottle (r " << scene.bottle_radius_m * 100 << " cm, h "
            << scene.bottle_height_m * 100 << " cm) " << o.distance_m << " m ahead, drone at "
            << frame.pose.position_m.z() << " m\n";
  std::cout << "  status                    " << kPlanStatusNames.name(plan.status) << (plan.reason.empty() ? "" : ": ")
            << plan.reason << "\n";
  print_vector("target (world)", plan.target_world.metres);
  print_vector("bottle centre (truth)", frame.bottle_center_world.metres);
  print_vector("error (world)", plan.target_world.metres - frame.bottle_center_world.metres);
  std::cout << "  grasp width               " << std::setprecision(4) << plan.grasp_width_m << " m (truth "
            << 2 * scene.bottle_radius_m << " m)\n";
  std::cout << "  grasp yaw                 " << std::setprecision(2) << plan.grasp_yaw_deg << " deg\n";
  std::cout << "  points masked/voxel/radius " << plan.counts.masked << " / " << plan.counts.after_voxel << " / "
            << plan.counts.after_radius << ", candidates " << plan.counts.candidates << "\n";
  std::cout << "  planning time             " << std::setprecision(3) << plan.timings.total_ms << " ms\n";
  print_segmented_plan(frame, planner);
  std::cout << "  wrote " << base << "_{color,depth,mask,overlay}.png, _cloud.ply, _plan.json\n";
  if (!o.quiet_json) std::cout << to_json(plan).dump(2) << "\n";
}

}  // namespace

void add_demo_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<DemoOptions>();
  CLI::App* cmd = app.add_subcommand("demo", std::string(summary_of("demo")));
  cmd->add_option("--out-dir", options->out_dir, "folder for the images, cloud and plan")->capture_default_str();
  cmd->add_option("--distance", options->distance_m, "horizontal distance to the bottle (m)")
      ->capture_default_str()
      ->check(CLI::Range(0.4, 3.0));
  cmd->add_option("--depth-noise", options->depth_noise_m, "depth noise sigma (m)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.05));
  cmd->add_flag("--no-json", options->quiet_json, "print the summary only");
  cmd->callback([options, &exit_code] { exit_code = run_reporting_errors("demo", [&] { run_demo(*options); }); });
}

}  // namespace swoop::app
