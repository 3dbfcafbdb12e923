#pragma once
// What the localization experiment shows: per-axis error statistics of each
// centre estimate beside the paper's numbers, the share within the object's
// half width, a grasp check, a per-measurement CSV, and two figures.

#include <array>
#include <nlohmann/json.hpp>
#include <string>

#include "eval/localization_experiment.h"

namespace swoop {

struct AxisError {
  double rmse_m = 0.0, bias_m = 0.0, mae_m = 0.0;
};

struct EstimatorReport {
  std::string name;
  std::size_t estimates = 0;
  std::array<AxisError, 3> world;  // x, y, z
  AxisError along_view, across_view;
  double rmse_3d_m = 0.0;
  // The horizontal error's size (along and across together): where a drone is sent, and how far it can be off.
  double horizontal_median_m = 0.0, horizontal_p95_m = 0.0, horizontal_max_m = 0.0;
  double within_half_width = 0.0;  // share with |y error| <= the object's half width (the paper's column)
  double grasp_success = 0.0;      // share of all measurements the grasp check passes
};

struct LocalizationReport {
  std::size_t measurements = 0, localized = 0, planned = 0;
  double mean_mask_iou = 0.0;
  double half_width_m = 0.0;
  EstimatorReport paper, ours;  // visible centroid, round section
};

// The paper's numbers for the bottle and the teddy bear (REFERENCE.md); nothing for other objects.
struct PaperNumbers {
  std::array<double, 3> error_m;
  double within_width, grasp_success;
};
std::optional<PaperNumbers> paper_numbers(ObjectKind object);

// Grasp check: a usable plan whose contacts land on the object, with the estimate within the object's half
// width of the truth horizontally (across and along the swoop) and within 5 cm vertically.
LocalizationReport summarise(const LocalizationRun& run);
std::string report_text(const LocalizationRun& run, const LocalizationReport& report);

// The report's numbers (metres and shares), for scripts.
nlohmann::json to_json(const LocalizationRun& run, const LocalizationReport& report);

// One row per measurement: grid point, poses, truth, both estimates and their errors, status.
void write_localization_csv(const LocalizationRun& run, const std::string& path);
// error_distribution.png (histograms per axis, both estimators) and error_grid.png (mean error at each grid
// position, both estimators) in `dir`.
void draw_localization_figures(const LocalizationRun& run, const std::string& dir);

}  // namespace swoop
