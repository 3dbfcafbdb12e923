// `swoop bench`: our perception core against Open3D 0.16 doing the same steps
// on the same real frames, in one run, single-threaded; medians and ratios.

#include <open3d/geometry/BoundingVolume.h>
#include <open3d/geometry/PointCloud.h>

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/bench_support.h"
#include "app/command_list.h"
#include "app/commands.h"
#include "cloud/radius_outlier_removal.h"
#include "cloud/voxel_downsample.h"
#include "core/error.h"
#include "core/stopwatch.h"
#include "grasp/grasp_planner.h"
#include "io/cloud_io.h"
#include "io/real_data.h"
#include "reference/open3d_reference.h"

namespace swoop::app {

namespace {

struct BenchOptions {
  std::string data_dir;
  std::string json_path;
  int repeat = 30;
  bool all_masked = false;
  bool codecs = false;
  bool transport = false;
  bool segmenters = false;
  bool range = false;
  SegmenterModels models;
};

struct Comparison {
  std::string name;
  std::string ours_label, theirs_label;
  std::vector<double> ours, theirs;
  double ratio() const { return median(theirs) / std::max(median(ours), 1e-9); }
};

void bench_frame(const RealFrame& frame, const CloudStageConfig& config, int repeat, std::vector<Comparison>& steps,
                 nlohmann::json& per_frame) {
  const CameraIntrinsics& k = frame.files.intrinsics;
  const MaskedCloudBuilder builder(k, config.depth_range);
  const VoxelDownsample voxel(config.voxel_size_m);
  const RadiusOutlierRemoval radius(config.radius_min_neighbours, config.radius_m);
  const PointCloud raw = builder.build(frame.depth, frame.mask, frame.color_bgr);
  const PointCloud voxelised = voxel.apply(raw);
  const PointCloud filtered = radius.apply(voxelised);
  const auto raw_o3d = reference::to_open3d(raw);
  const auto voxelised_o3d = reference::to_open3d(voxelised);
  const auto filtered_o3d = reference::to_open3d(filtered);
  const auto nb = static_cast<std::size_t>(config.radius_min_neighbours);
  const double max_m = config.depth_range.max_m;
  using reference::MaskingStyle;

  append(steps[0].ours, runs(repeat, [&] { return builder.build(frame.depth, frame.mask, frame.color_bgr).size(); }));
  append(steps[0].theirs, runs(repeat, [&] {
           return reference::build_masked_cloud(k, frame.depth, frame.mask, frame.color_bgr, max_m,
                                                MaskingStyle::masked_depth)
               ->points_.size();
         }));
  append(steps[1].ours, runs(repeat, [&] { return voxel.apply(raw).size(); }));
  append(steps[1].theirs, runs(repeat, [&] { return raw_o3d.VoxelDownSample(config.voxel_size_m)->points_.size(); }));
  append(steps[2].ours, runs(repeat, [&] { return radius.inliers(voxelised).size(); }));
  append(steps[2].theirs,
         runs(repeat, [&] { return std::get<1>(voxelised_o3d.RemoveRadiusOutliers(nb, config.radius_m)).size(); }));
  append(steps[3].ours, runs(repeat, [&] { return principal_axes(filtered).extents_m.size(); }));
  append(steps[3].theirs, runs(repeat, [&] {
           const auto [mean, covariance] = filtered_o3d.ComputeMeanAndCovariance();
           return filtered_o3d.GetOrientedBoundingBox(true).extent_.size() + static_cast<std::size_t>(mean.size());
         }));
  const auto ours_total = runs(
      repeat, [&] { return run_cloud_stage(builder, frame.depth, frame.mask, frame.color_bgr, config).cloud.size(); });
  const auto theirs_total = runs(
      repeat, [&] { return reference::run_cloud_stage(k, frame.depth, frame.mask, frame.color_bgr, config).points; });
  const auto original_total = runs(repeat, [&] {
    return reference::run_cloud_stage(k, frame.depth, frame.mask, frame.color_bgr, config,
                                      MaskingStyle::original_black_points)
        .points;
  });
  append(steps[4].ours, ours_total);
  append(steps[4].theirs, theirs_total);
  append(steps[5].ours, ours_total);
  append(steps[5].theirs, original_total);
  per_frame.push_back({{"frame", frame.files.name},
                       {"points_masked", raw.size()},
                       {"points_after_voxel", voxelised.size()},
                       {"points_after_radius", filtered.size()},
                       {"ours_median_ms", median(ours_total)},
                       {"open3d_median_ms", median(theirs_total)},
                       {"ratio", median(theirs_total) / std::max(median(ours_total), 1e-9)},
                       {"open3d_original_way_median_ms", median(original_total)},
                       {"ratio_original_way", median(original_total) / std::max(median(ours_total), 1e-9)}});
}

void bench_contacts(const std::string& data_dir, int repeat, Comparison& contacts, nlohmann::json& per_cloud) {
  PlannerConfig config;
  const GraspPlanner planner(config, d455_color_640x480());
  for (const RealCloudFile& file : real_clouds(data_dir)) {
    if (!file.flipped_axes || file.name.find("full") != std::string::npos) continue;
    const GraspPlan plan = planner.plan(read_point_cloud(file.path, true), DronePose{});
    if (plan.candidates.size() < 2) continue;
    const ClosingAxis axis = line_of_sight_closing_axis(plan.fused_axes, true);
    // As the planner does it: across the line of sight, over the seen candidates.
    const auto seen = seen_candidates(plan.candidates, plan.object_cloud.size());
    const auto ours = runs(repeat, [&] { return contacts_along_axis(plan.fused_cloud, seen, axis)->first; });
    const auto original =
        runs(repeat, [&] { return contacts_original_farthest_pair(plan.fused_cloud, plan.candidates)->first; });
    append(contacts.ours, ours);
    append(contacts.theirs, original);
    per_cloud.push_back({{"cloud", file.name},
                         {"points", plan.object_cloud.size()},
                         {"candidates", plan.candidates.size()},
                         {"across_line_of_sight_median_ms", median(ours)},
                         {"original_pair_search_median_ms", median(original)},
                         {"whole_plan_ms", plan.timings.total_ms}});
  }
}

void print_table(const std::vector<Comparison>& rows) {
  std::cout << std::left << std::setw(34) << "stage" << std::right << std::setw(10) << "ours ms" << std::setw(16)
            << "baseline ms" << std::setw(10) << "ratio"
            << "   baseline\n";
  for (const Comparison& c : rows) {
    std::cout << std::left << std::setw(34) << c.name << std::right << std::defaultfloat << std::setprecision(4)
              << std::setw(10) << median(c.ours) << std::setw(16) << median(c.theirs) << std::fixed
              << std::setprecision(1) << std::setw(9) << c.ratio() << "x   " << c.theirs_label << "\n";
  }
}

nlohmann::json to_json(const std::vector<Comparison>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const Comparison& c : rows) {
    out.push_back({{"stage", c.name},
                   {"ours", c.ours_label},
                   {"baseline", c.theirs_label},
                   {"ours_median_ms", median(c.ours)},
                   {"baseline_median_ms", median(c.theirs)},
                   {"ratio", c.ratio()},
                   {"samples", c.ours.size()}});
  }
  return out;
}

void run_bench(const BenchOptions& o) {
  const std::string data_dir = o.data_dir.empty() ? default_data_dir() : o.data_dir;
  if (o.segmenters) return run_segmenter_bench(data_dir, o.repeat, o.models, o.json_path);
  if (o.range) return run_range_bench(data_dir, o.repeat, o.json_path);
  reference::use_single_thread();
  if (o.codecs) return run_codec_bench(data_dir, o.repeat, o.json_path);
  if (o.transport) return run_transport_bench(data_dir, o.repeat, o.json_path);
  std::vector<RealFrameFiles> frames = real_masked_frames(data_dir);
  if (!o.all_masked) std::erase_if(frames, [](const auto& f) { return f.set != "rgbd_6dof_graspnet"; });
  if (frames.empty()) throw Error(ErrorCode::file_not_found, data_dir + ": no masked RGB-D frames found");

  const CloudStageConfig config;
  std::vector<Comparison> steps = {
      {"masked frame -> cloud", "MaskedCloudBuilder", "CreateFromRGBDImage (masked depth)", {}, {}},
      {"voxel downsample 1 cm", "VoxelDownsample", "PointCloud::VoxelDownSample", {}, {}},
      {"radius filter 16 in 5 cm", "RadiusOutlierRemoval", "PointCloud::RemoveRadiusOutliers", {}, {}},
      {"centroid + axes", "principal_axes", "ComputeMeanAndCovariance + robust OBB", {}, {}},
      {"whole cloud stage", "run_cloud_stage", "Open3D, masked depth", {}, {}},
      {"whole cloud stage, original's way", "run_cloud_stage", "Open3D, whole frame then drop black points", {}, {}}};
  nlohmann::json per_frame = nlohmann::json::array();
  std::cout << "swoop bench: " << frames.size() << " real frame(s) from " << data_dir << ", " << o.repeat
            << " runs each, one thread\n";
  for (const RealFrameFiles& files : frames) bench_frame(load_real_frame(files), config, o.repeat, steps, per_frame);

  std::vector<Comparison> contact_rows = {
      {"contact pair (d455 clouds)", "contacts_along_axis", "original O(N^2) pair search, in C++", {}, {}}};
  nlohmann::json per_cloud = nlohmann::json::array();
  bench_contacts(data_dir, o.repeat, contact_rows[0], per_cloud);

  std::cout << "\nPer stage, median over all frames and runs (ratio = baseline / ours):\n";
  print_table(steps);
  std::cout << "\nWhole cloud stage per frame:\n";
  for (const auto& f : per_frame) {
    std::cout << "  " << std::left << std::setw(14) << f["frame"].get<std::string>() << std::right << std::setw(7)
              << f["points_masked"].get<std::size_t>() << " pts -> " << std::setw(5)
              << f["points_after_radius"].get<std::size_t>() << "   ours " << std::setprecision(3)
              << f["ours_median_ms"].get<double>() << " ms; Open3D masked depth " << f["open3d_median_ms"].get<double>()
              << " ms (" << std::setprecision(1) << f["ratio"].get<double>() << "x), original's way "
              << std::setprecision(3) << f["open3d_original_way_median_ms"].get<double>() << " ms ("
              << std::setprecision(1) << f["ratio_original_way"].get<double>() << "x)\n";
  }
  if (!contact_rows[0].ours.empty()) {
    std::cout << "\nContact pair search on the original's clouds (the original's Python took 25-45 ms):\n";
    print_table(contact_rows);
    for (const auto& c : per_cloud) {
      std::cout << "  " << std::left << std::setw(26) << c["cloud"].get<std::string>() << std::right << std::setw(5)
                << c["points"].get<std::size_t>() << " pts, " << std::setw(3) << c["candidates"].get<std::size_t>()
                << " candidates, whole plan " << std::defaultfloat << std::setprecision(3)
                << c["whole_plan_ms"].get<double>() << " ms\n";
    }
  }
  if (!o.json_path.empty()) {
    std::ofstream out(o.json_path);
    out << nlohmann::json{{"data_dir", data_dir},
                          {"repeat", o.repeat},
                          {"threads", 1},
                          {"stages", to_json(steps)},
                          {"per_frame", per_frame},
                          {"contacts", to_json(contact_rows)},
                          {"contacts_per_cloud", per_cloud}}
               .dump(2)
        << "\n";
    if (!out) throw Error(ErrorCode::unreadable_file, o.json_path + ": cannot write");
  }
}

}  // namespace

void add_bench_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", std::string(summary_of("bench")));
  cmd->add_option("--data", options->data_dir, "data folder (default: $SWOOP_DATA_DIR or ../shared/data)");
  cmd->add_option("--json", options->json_path, "also write the numbers as JSON to this file");
  cmd->add_option("--repeat", options->repeat, "runs per frame")->capture_default_str()->check(CLI::Range(1, 10000));
  cmd->add_flag("--all-masked", options->all_masked, "every masked frame, not only the 6-DoF GraspNet ones");
  cmd->add_flag("--codecs", options->codecs, "the codec table (ratio, encode and decode time) instead");
  cmd->add_flag("--segmenters", options->segmenters,
                "ms per frame of each segmentation backend on the real colour frames, each network on every engine "
                "(ONNX Runtime, OpenCV DNN; YOLOX when its model is found, Mask R-CNN and YOLOv5-seg when their "
                "files are given), and the YOLOX detector alone per engine, instead");
  cmd->add_flag("--range", options->range,
                "how far the mustard bottle is still found (the real frame seen from farther), with the detector "
                "alone, with tiles and with the zoom on a track, instead");
  cmd->add_option("--yolox-model", options->models.yolox, "--segmenters: the YOLOX model (default: YOLOX-Nano's)");
  cmd->add_option("--maskrcnn-graph", options->models.maskrcnn_graph, "--segmenters: Mask R-CNN's text graph");
  cmd->add_option("--maskrcnn-weights", options->models.maskrcnn_weights, "--segmenters: its frozen graph");
  cmd->add_option("--yoloseg-model", options->models.yoloseg, "--segmenters: a YOLOv5-seg ONNX export (640 px)");
  cmd->add_flag("--transport", options->transport,
                "per-pair encode + transit + decode over loopback, native protocol vs the imagezmq way, instead");
  cmd->callback([options, &exit_code] { exit_code = run_reporting_errors("bench", [&] { run_bench(*options); }); });
}

}  // namespace swoop::app
