// `swoop eval localization`: the paper's localization experiment on simulated D455 scenes.

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/command_list.h"
#include "app/commands.h"
#include "app/config_options.h"
#include "core/stopwatch.h"
#include "eval/localization_report.h"

namespace swoop::app {

namespace {

struct EvalOptions {
  std::string object = "bottle", masks = "degraded", mesh, mesh_class = "bottle", out_dir = "swoop_eval_output";
  std::string json_path;
  ConfigOptions config;
  std::vector<double> distances, laterals;
  double mesh_scale = 1.0, height_m = 0.85, stand_m = 0.0, noise_scale = 1.0;
  std::vector<double> hover_jitter{0.01, 0.01}, mocap_noise{0.001, 0.002};
  std::vector<double> bottle{0.035, 0.15, 0.04, 0.013, 0.03};
  int per_position = 19;
  std::uint32_t seed = 1;
  std::vector<std::uint32_t> seeds;  // several runs, each with its own draws
  bool distractors = false, fixed_heading = false, quiet = false;
};

LocalizationConfig experiment_config(const EvalOptions& o) {
  LocalizationConfig c;
  c.object = parse_or_fail([&] { return kObjectNames.parse(o.object); });
  c.masks = parse_or_fail([&] { return kMaskSourceNames.parse(o.masks); });
  c.bottle = {o.bottle[0], o.bottle[1], o.bottle[2], o.bottle[3], o.bottle[4]};
  if (*std::min_element(o.bottle.begin(), o.bottle.end()) <= 0.0 || o.bottle[3] > o.bottle[0]) {
    throw Error(ErrorCode::invalid_argument, "--bottle needs positive sizes and a neck no wider than the body");
  }
  c.mesh_path = o.mesh;
  c.mesh_class = o.mesh_class;
  c.mesh_scale = o.mesh_scale;
  if (c.object == ObjectKind::mesh && o.mesh.empty())
    throw Error(ErrorCode::invalid_argument, "--object mesh needs --mesh FILE");
  if (!o.distances.empty()) c.grid.distances_m = o.distances;
  if (!o.laterals.empty()) c.grid.laterals_m = o.laterals;
  c.grid.measurements_per_position = o.per_position;
  c.hover_height_m = o.height_m;
  c.stand_height_m = o.stand_m;
  c.distractors = o.distractors;
  c.aim_at_object = !o.fixed_heading;
  c.sensor.noise_scale = o.noise_scale;
  c.hover_jitter_m = o.hover_jitter[0];
  c.hover_jitter_rad = o.hover_jitter[1];
  c.mocap_noise_m = o.mocap_noise[0];
  c.mocap_noise_rad = o.mocap_noise[1];
  const SwoopConfig settings = o.config.load();
  c.planner = settings.planner;
  c.segmenter = segmenter_config(settings);
  c.seed = o.seed;
  return c;
}

// A bar on a terminal; a line every tenth elsewhere (logs stay readable).
Progress progress_bar(bool quiet) {
  if (quiet) return {};
  const bool terminal = ::isatty(STDERR_FILENO);
  return [terminal, last_tenth = -1](std::size_t done, std::size_t total) mutable {
    const int tenth = static_cast<int>(10 * done / total);
    if (terminal) {
      const int filled = static_cast<int>(40 * done / total);
      std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '=')
                << std::string(static_cast<std::size_t>(40 - filled), ' ') << "] " << done << "/" << total
                << (done == total ? "\n" : "") << std::flush;
    } else if (tenth != last_tenth) {
      std::cerr << "eval: " << done << "/" << total << " measurements\n";
    }
    last_tenth = tenth;
  };
}

// One seed's run: its report, CSV and figures in `out_dir`.
nlohmann::json run_one(const EvalOptions& o, std::uint32_t seed, const std::string& out_dir,
                       std::vector<std::pair<std::uint32_t, LocalizationReport>>& reports) {
  EvalOptions seeded = o;
  seeded.seed = seed;
  std::filesystem::create_directories(out_dir);
  const Stopwatch watch;
  const LocalizationRun run = run_localization(experiment_config(seeded), progress_bar(o.quiet));
  const double seconds = watch.elapsed_ms() / 1000.0;
  const LocalizationReport report = summarise(run);
  std::cout << report_text(run, report);
  write_localization_csv(run, out_dir + "/localization.csv");
  draw_localization_figures(run, out_dir);
  std::cout << "  " << run.measurements.size() << " measurements in " << seconds << " s; wrote " << out_dir
            << "/{localization.csv,error_distribution.png,error_grid.png}\n";
  reports.emplace_back(seed, report);
  return to_json(run, report);
}

// Seed by seed, the numbers that say whether a drone could be sent off the object: along-view RMSE and the
// horizontal error's median, p95 and max, for both estimators.
void print_seed_table(const std::vector<std::pair<std::uint32_t, LocalizationReport>>& reports) {
  std::cout << "\nper seed, cm           along RMSE   horizontal median    p95    max\n"
            << std::fixed << std::setprecision(2);
  for (const auto& [seed, r] : reports) {
    for (const EstimatorReport* e : {&r.paper, &r.ours}) {
      std::cout << "  seed " << std::left << std::setw(4) << seed << std::setw(28) << e->name << std::right
                << std::setw(7) << e->along_view.rmse_m * 100 << std::setw(14) << e->horizontal_median_m * 100
                << std::setw(8) << e->horizontal_p95_m * 100 << std::setw(7) << e->horizontal_max_m * 100 << "\n";
    }
  }
}

void run_eval(const EvalOptions& o) {
  std::vector<std::pair<std::uint32_t, LocalizationReport>> reports;
  nlohmann::json json;
  if (o.seeds.empty()) {
    json = run_one(o, o.seed, o.out_dir, reports);
  } else {
    json = nlohmann::json::array();
    for (std::uint32_t seed : o.seeds) {
      json.push_back(run_one(o, seed, o.out_dir + "/seed_" + std::to_string(seed), reports));
      json.back()["seed"] = seed;
    }
    print_seed_table(reports);
  }
  if (!o.json_path.empty()) {
    std::ofstream file(o.json_path);
    if (!(file << json.dump(2) << "\n")) throw Error(ErrorCode::unreadable_file, o.json_path + ": cannot write");
  }
}

}  // namespace

void add_eval_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* eval = app.add_subcommand("eval", std::string(summary_of("eval")));
  eval->require_subcommand(1);
  CLI::App* cmd = eval->add_subcommand("localization", "Localization error over the paper's grid of drone positions");
  cmd->add_option("--object", o->object, "bottle, teddy, cup, box, or mesh (with --mesh)")->capture_default_str();
  cmd->add_option("--masks", o->masks, "ideal, degraded (Mask R-CNN-like), box (a detector's box masked from depth), geometric, maskrcnn, yoloseg or "
                  "yolox")
      ->capture_default_str();
  cmd->add_option("--bottle", o->bottle,
                  "bottle body radius, body height, shoulder height, neck radius, neck height (m)")
      ->expected(5)
      ->capture_default_str();
  cmd->add_option("--mesh", o->mesh, "a closed PLY/OBJ mesh in metres for --object mesh");
  cmd->add_option("--mesh-class", o->mesh_class, "its COCO class (for maskrcnn)")->capture_default_str();
  cmd->add_option("--mesh-scale", o->mesh_scale, "scale the mesh by this")->capture_default_str();
  cmd->add_option("--per-position", o->per_position, "measurements per grid position")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--distances", o->distances, "distances ahead of the object, m (default: the paper's 0.6 ... 1.8)");
  cmd->add_option("--laterals", o->laterals, "lateral offsets, m (default: the paper's -1.5 ... 1.5)");
  cmd->add_option("--height", o->height_m, "hover height above the floor, m")->capture_default_str();
  cmd->add_option(
      "--stand", o->stand_m,
      "put the object on a stand this high, m (0: on the floor); with --distractors a table holding all three");
  cmd->add_flag("--distractors", o->distractors, "a box and a cup beside the object");
  cmd->add_flag("--fixed-heading", o->fixed_heading, "keep yaw 0 (along +x) instead of facing the object");
  cmd->add_option("--noise-scale", o->noise_scale, "scale the sensor's noise (0: perfect sensor)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--hover-jitter", o->hover_jitter, "sigma of the true pose around the grid point: m rad")
      ->expected(2)
      ->capture_default_str();
  cmd->add_option("--mocap-noise", o->mocap_noise, "sigma of the reported pose around the true one: m rad")
      ->expected(2)
      ->capture_default_str();
  add_config_options(cmd, o->config, "configuration JSON: the planner's and the segmenters' sections");
  add_setting_option(cmd, o->config, "--maskrcnn-graph", "segmentation.maskrcnn.graph_path");
  add_setting_option(cmd, o->config, "--maskrcnn-weights", "segmentation.maskrcnn.weights_path");
  add_setting_option(cmd, o->config, "--yoloseg-model", "segmentation.yoloseg.model_path");
  add_setting_option(cmd, o->config, "--yolox-model", "segmentation.yolox.model_path");
  auto* seed = cmd->add_option("--seed", o->seed, "seed of every random draw")->capture_default_str();
  cmd->add_option("--seeds", o->seeds,
                  "run once per seed (each run's files in OUT_DIR/seed_N, the JSON an array) and end with a table "
                  "of each seed's along-view RMSE and horizontal median, p95 and max")
      ->excludes(seed);
  cmd->add_option("--out-dir", o->out_dir, "folder for the CSV and the figures")->capture_default_str();
  cmd->add_option("--json", o->json_path, "also write the report's numbers as JSON to this file");
  cmd->add_flag("--quiet", o->quiet, "no progress output");
  cmd->callback([o, &exit_code] { exit_code = run_reporting_errors("eval", [&] { run_eval(*o); }); });
}

}  // namespace swoop::app
