#include "eval/localization_report.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/error.h"
#include "core/statistics.h"
#include "io/image_io.h"

namespace swoop {

namespace {

constexpr double kVerticalTolerance = 0.05;

// The estimate of one estimator for a measurement; nothing when the measurement gave no plan.
std::optional<Eigen::Vector3d> estimate(const LocalizationMeasurement& m, bool ours) {
  if (!m.localized) return std::nullopt;
  return ours ? m.ours_m : m.visible_centroid_m;
}

Eigen::Vector3d across(const Eigen::Vector3d& view) { return Eigen::Vector3d::UnitZ().cross(view); }

AxisError axis_error(const std::vector<double>& errors) {
  AxisError a;
  if (errors.empty()) return a;
  for (double e : errors) {
    a.rmse_m += e * e;
    a.bias_m += e;
    a.mae_m += std::abs(e);
  }
  const auto n = static_cast<double>(errors.size());
  a.rmse_m = std::sqrt(a.rmse_m / n);
  a.bias_m /= n;
  a.mae_m /= n;
  return a;
}

EstimatorReport report_for(const LocalizationRun& run, bool ours, double half_width) {
  EstimatorReport r;
  r.name = ours ? "round section (ours)" : "visible centroid (paper's)";
  std::array<std::vector<double>, 5> errors;  // x, y, z, along, across
  std::vector<double> horizontal;
  double squared_3d = 0.0;
  std::size_t within = 0, grasped = 0;
  for (const LocalizationMeasurement& m : run.measurements) {
    const auto e_opt = estimate(m, ours);
    if (!e_opt) continue;
    const Eigen::Vector3d e = *e_opt - m.truth_m;
    const double along = e.dot(m.view_direction), side = e.dot(across(m.view_direction));
    for (int i = 0; i < 3; ++i) errors[static_cast<std::size_t>(i)].push_back(e[i]);
    errors[3].push_back(along);
    errors[4].push_back(side);
    horizontal.push_back(std::hypot(along, side));
    squared_3d += e.squaredNorm();
    within += std::abs(e.y()) <= half_width;
    grasped += m.planned && m.contacts_on_object && std::abs(along) <= half_width && std::abs(side) <= half_width &&
               std::abs(e.z()) <= kVerticalTolerance;
  }
  r.estimates = errors[0].size();
  for (std::size_t i = 0; i < 3; ++i) r.world[i] = axis_error(errors[i]);
  r.along_view = axis_error(errors[3]);
  r.across_view = axis_error(errors[4]);
  if (r.estimates == 0) return r;
  r.rmse_3d_m = std::sqrt(squared_3d / static_cast<double>(r.estimates));
  r.horizontal_median_m = quantile(horizontal, 0.5);
  r.horizontal_p95_m = quantile(horizontal, 0.95);
  r.horizontal_max_m = quantile(horizontal, 1.0);
  r.within_half_width = static_cast<double>(within) / static_cast<double>(r.estimates);
  r.grasp_success = static_cast<double>(grasped) / static_cast<double>(run.measurements.size());
  return r;
}

std::string cm(double metres, int width = 7) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << std::setw(width) << metres * 100.0;
  return s.str();
}

std::string percent(double share, int width = 8) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(0) << std::setw(width - 1) << share * 100.0 << "%";
  return s.str();
}

// Why measurements gave no usable plan, e.g. " (too_wide 50, no_contacts 4)".
std::string failure_summary(const LocalizationRun& run) {
  std::map<std::string, int> statuses;
  for (const LocalizationMeasurement& m : run.measurements) {
    if (!m.planned) ++statuses[m.status];
  }
  std::string out;
  for (const auto& [status, count] : statuses)
    out += (out.empty() ? " (" : ", ") + status + " " + std::to_string(count);
  return out.empty() ? out : out + ")";
}

void print_estimator(std::ostringstream& out, const EstimatorReport& r) {
  out << "  " << std::left << std::setw(28) << r.name << std::right << " RMSE" << cm(r.world[0].rmse_m)
      << cm(r.world[1].rmse_m) << cm(r.world[2].rmse_m) << cm(r.rmse_3d_m) << cm(r.along_view.rmse_m)
      << cm(r.across_view.rmse_m) << percent(r.within_half_width, 12) << percent(r.grasp_success) << "\n";
  out << "  " << std::setw(28) << ""
      << " bias" << cm(r.world[0].bias_m) << cm(r.world[1].bias_m) << cm(r.world[2].bias_m) << std::setw(7) << ""
      << cm(r.along_view.bias_m) << cm(r.across_view.bias_m) << "\n";
  out << "  " << std::setw(28) << ""
      << " horizontal error: median" << cm(r.horizontal_median_m) << "  p95" << cm(r.horizontal_p95_m) << "  max"
      << cm(r.horizontal_max_m) << "\n";
}

}  // namespace

std::optional<PaperNumbers> paper_numbers(ObjectKind object) {
  if (object == ObjectKind::bottle) return PaperNumbers{{0.013, 0.027, 0.045}, 0.70, 0.64};
  if (object == ObjectKind::teddy) return PaperNumbers{{0.062, 0.029, 0.017}, 0.90, 0.89};
  return std::nullopt;
}

LocalizationReport summarise(const LocalizationRun& run) {
  LocalizationReport r;
  r.measurements = run.measurements.size();
  r.half_width_m = run.target.bounds.sizes().y() / 2;
  double iou = 0.0;
  for (const LocalizationMeasurement& m : run.measurements) {
    r.localized += m.localized;
    r.planned += m.planned;
    iou += m.mask_iou;
  }
  if (r.measurements) r.mean_mask_iou = iou / static_cast<double>(r.measurements);
  r.paper = report_for(run, false, r.half_width_m);
  r.ours = report_for(run, true, r.half_width_m);
  return r;
}

namespace {

// Per distance ahead: how many were planned on, and our horizontal error, where range tells.
void print_by_distance(std::ostream& out, const LocalizationRun& run) {
  out << "  by distance ahead (m):  planned     ours horizontal, cm: median    max\n";
  for (double d : run.config.grid.distances_m) {
    int total = 0, planned = 0;
    std::vector<double> errors;
    for (const LocalizationMeasurement& m : run.measurements) {
      if (m.distance_m != d) continue;
      ++total;
      if (!m.planned) continue;
      ++planned;
      errors.push_back((m.ours_m - m.truth_m).head<2>().norm());
    }
    out << "  " << std::setw(8) << std::setprecision(3) << d << std::setw(15)
        << (std::to_string(planned) + " of " + std::to_string(total));
    if (!errors.empty()) {
      out << std::setw(31) << cm(median(errors), 0) << std::setw(7)
          << cm(*std::max_element(errors.begin(), errors.end()), 0);
    }
    out << "\n";
  }
}

}  // namespace

std::string report_text(const LocalizationRun& run, const LocalizationReport& r) {
  const LocalizationGrid& g = run.config.grid;
  std::ostringstream out;
  const Eigen::Vector3d& truth = run.target.centre_world.metres;
  out << "swoop eval localization: " << kObjectNames.name(run.config.object) << ", "
      << kMaskSourceNames.name(run.config.masks) << " masks (mean IoU " << std::setprecision(3) << r.mean_mask_iou
      << "), truth centre (" << cm(truth.x(), 0) << "," << cm(truth.y(), 0) << "," << cm(truth.z(), 0)
      << ") cm, half width " << cm(r.half_width_m, 0) << " cm\n  " << r.measurements << " measurements at "
      << g.distances_m.size() * g.laterals_m.size() << " positions: " << r.localized << " localized, " << r.planned
      << " with a usable grasp plan" << failure_summary(run) << "\n";
  out << "  errors in cm                      x      y      z    3-D  along across  |y|<=w/2   grasp\n";
  if (const auto paper = paper_numbers(run.config.object)) {
    out << "  " << std::left << std::setw(28) << "the paper (real flights)" << std::right << "     "
        << cm(paper->error_m[0]) << cm(paper->error_m[1]) << cm(paper->error_m[2]) << std::setw(21) << ""
        << percent(paper->within_width, 12) << percent(paper->grasp_success) << "\n";
  }
  print_estimator(out, r.paper);
  print_estimator(out, r.ours);
  print_by_distance(out, run);
  out << "  along / across: horizontal, along the camera's view of the object and across it; grasp: contacts on "
         "the object and the estimate within w/2 horizontally, 5 cm vertically\n";
  return out.str();
}

namespace {

nlohmann::json to_json(const AxisError& a) { return {{"rmse_m", a.rmse_m}, {"bias_m", a.bias_m}, {"mae_m", a.mae_m}}; }

nlohmann::json to_json(const EstimatorReport& r) {
  return {{"name", r.name},
          {"estimates", r.estimates},
          {"x", to_json(r.world[0])},
          {"y", to_json(r.world[1])},
          {"z", to_json(r.world[2])},
          {"along_view", to_json(r.along_view)},
          {"across_view", to_json(r.across_view)},
          {"rmse_3d_m", r.rmse_3d_m},
          {"horizontal_median_m", r.horizontal_median_m},
          {"horizontal_p95_m", r.horizontal_p95_m},
          {"horizontal_max_m", r.horizontal_max_m},
          {"within_half_width", r.within_half_width},
          {"grasp_success", r.grasp_success}};
}

}  // namespace

nlohmann::json to_json(const LocalizationRun& run, const LocalizationReport& r) {
  nlohmann::json out = {{"object", kObjectNames.name(run.config.object)},
                        {"masks", kMaskSourceNames.name(run.config.masks)},
                        {"seed", run.config.seed},
                        {"measurements", r.measurements},
                        {"localized", r.localized},
                        {"planned", r.planned},
                        {"mean_mask_iou", r.mean_mask_iou},
                        {"half_width_m", r.half_width_m},
                        {"visible_centroid", to_json(r.paper)},
                        {"round_section", to_json(r.ours)}};
  if (const auto paper = paper_numbers(run.config.object)) {
    out["paper"] = {
        {"error_m", paper->error_m}, {"within_width", paper->within_width}, {"grasp_success", paper->grasp_success}};
  }
  return out;
}

void write_localization_csv(const LocalizationRun& run, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw Error(ErrorCode::unreadable_file, path + ": cannot write");
  out << "position,repetition,distance_m,lateral_m,true_x_m,true_y_m,true_z_m,true_yaw_rad,reported_x_m,"
         "reported_y_m,reported_z_m,reported_roll_rad,reported_pitch_rad,reported_yaw_rad,truth_x_m,truth_y_m,"
         "truth_z_m,localized,planned,mask_iou,centroid_x_m,centroid_y_m,centroid_z_m,section_x_m,section_y_m,section_"
         "z_m,"
         "centroid_err_x_m,centroid_err_y_m,centroid_err_z_m,section_err_x_m,section_err_y_m,section_err_z_m,"
         "contacts_on_object,status,reason,centre_note\n"
      << std::setprecision(6);
  for (const LocalizationMeasurement& m : run.measurements) {
    const auto put = [&](const Eigen::Vector3d& v) { out << "," << v.x() << "," << v.y() << "," << v.z(); };
    out << m.position << "," << m.repetition << "," << m.distance_m << "," << m.lateral_m;
    put(m.true_pose.position_m);
    out << "," << m.true_pose.attitude.yaw_rad;
    put(m.reported_pose.position_m);
    out << "," << m.reported_pose.attitude.roll_rad << "," << m.reported_pose.attitude.pitch_rad << ","
        << m.reported_pose.attitude.yaw_rad;
    put(m.truth_m);
    out << "," << m.localized << "," << m.planned << "," << m.mask_iou;
    const Eigen::Vector3d section = estimate(m, true).value_or(Eigen::Vector3d::Zero());
    put(m.visible_centroid_m);
    put(section);
    put(m.visible_centroid_m - m.truth_m);
    put(section - m.truth_m);
    out << "," << m.contacts_on_object << "," << m.status << ",\"" << m.reason << "\",\"" << m.centre_note << "\"\n";
  }
}

namespace {

const cv::Scalar kPaperColour(40, 40, 220), kOursColour(200, 120, 20), kInk(40, 40, 40);

void text(cv::Mat& image, const std::string& s, cv::Point at, double scale = 0.45, cv::Scalar colour = kInk) {
  cv::putText(image, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

// One axis' error histogram, -10..10 cm in 5 mm bins, both estimators as outlines.
void histogram_panel(cv::Mat& image, const cv::Rect& area, const LocalizationRun& run, int axis, const char* name) {
  constexpr int kBins = 40;
  constexpr double kRange = 0.10;
  std::array<std::array<int, kBins>, 2> counts{};
  for (const LocalizationMeasurement& m : run.measurements) {
    for (int ours = 0; ours < 2; ++ours) {
      const auto e = estimate(m, ours == 1);
      if (!e) continue;
      const double value = (*e - m.truth_m)[axis];
      const int bin = std::clamp(static_cast<int>((value + kRange) / (2 * kRange) * kBins), 0, kBins - 1);
      ++counts[static_cast<std::size_t>(ours)][static_cast<std::size_t>(bin)];
    }
  }
  int peak = 1;
  for (const auto& c : counts) peak = std::max(peak, *std::max_element(c.begin(), c.end()));
  cv::rectangle(image, area, kInk);
  const double bin_w = static_cast<double>(area.width) / kBins;
  for (int ours = 0; ours < 2; ++ours) {
    std::vector<cv::Point> outline{{area.x, area.br().y}};
    for (int b = 0; b < kBins; ++b) {
      const int h = static_cast<int>(counts[static_cast<std::size_t>(ours)][static_cast<std::size_t>(b)] *
                                     (area.height - 10) / peak);
      const int x0 = area.x + static_cast<int>(b * bin_w), x1 = area.x + static_cast<int>((b + 1) * bin_w);
      outline.push_back({x0, area.br().y - h});
      outline.push_back({x1, area.br().y - h});
    }
    outline.push_back({area.br().x, area.br().y});
    cv::polylines(image, outline, false, ours ? kOursColour : kPaperColour, 2, cv::LINE_AA);
  }
  const int zero = area.x + area.width / 2;
  cv::line(image, {zero, area.y}, {zero, area.br().y}, kInk, 1);
  text(image, std::string("error in ") + name + " (cm)", {area.x + area.width / 2 - 55, area.br().y + 34});
  for (int cm_mark = -10; cm_mark <= 10; cm_mark += 5) {
    const int x = area.x + static_cast<int>((cm_mark + 10) / 20.0 * area.width);
    text(image, std::to_string(cm_mark), {x - 8, area.br().y + 16}, 0.4);
  }
}

cv::Scalar heat(double error_m) {
  const double t = std::clamp(error_m / 0.10, 0.0, 1.0);  // green at 0, red at 10 cm and beyond
  return {60, 200 * (1 - t) + 40, 60 + 180 * t};
}

void grid_panel(cv::Mat& image, cv::Point origin, const LocalizationRun& run, bool ours) {
  const LocalizationGrid& g = run.config.grid;
  constexpr int kCell = 56;
  const std::size_t columns = g.laterals_m.size();
  text(image, ours ? "round section (ours)" : "visible centroid (paper's)", {origin.x, origin.y - 28}, 0.5,
       ours ? kOursColour : kPaperColour);
  for (std::size_t row = 0; row < g.distances_m.size(); ++row) {
    for (std::size_t col = 0; col < columns; ++col) {
      double sum = 0.0;
      int n = 0;
      for (const LocalizationMeasurement& m : run.measurements) {
        const auto e = estimate(m, ours);
        if (m.position != row * columns + col || !e) continue;
        sum += (*e - m.truth_m).norm();
        ++n;
      }
      const cv::Rect cell(origin.x + static_cast<int>(col) * kCell, origin.y + static_cast<int>(row) * kCell, kCell,
                          kCell);
      cv::rectangle(image, cell, n ? heat(sum / n) : cv::Scalar(200, 200, 200), cv::FILLED);
      cv::rectangle(image, cell, cv::Scalar(255, 255, 255));
      std::ostringstream value;
      value << std::fixed << std::setprecision(1) << (n ? 100 * sum / n : 0.0);
      text(image, n ? value.str() : "-", {cell.x + 12, cell.y + 33}, 0.45, cv::Scalar(255, 255, 255));
    }
  }
  for (std::size_t col = 0; col < columns; ++col) {
    std::ostringstream label;
    label << std::setprecision(2) << g.laterals_m[col];
    text(image, label.str(), {origin.x + static_cast<int>(col) * kCell + 14, origin.y - 6}, 0.4);
  }
  for (std::size_t row = 0; row < g.distances_m.size(); ++row) {
    std::ostringstream label;
    label << std::setprecision(3) << g.distances_m[row];
    text(image, label.str(), {origin.x - 42, origin.y + static_cast<int>(row) * kCell + 33}, 0.4);
  }
}

}  // namespace

void draw_localization_figures(const LocalizationRun& run, const std::string& dir) {
  cv::Mat histograms(360, 1200, CV_8UC3, cv::Scalar(255, 255, 255));
  const char* names[] = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis)
    histogram_panel(histograms, {40 + axis * 390, 50, 350, 250}, run, axis, names[axis]);
  text(histograms,
       kObjectNames.name(run.config.object) + ", " + kMaskSourceNames.name(run.config.masks) +
           " masks: error per world axis",
       {40, 25}, 0.55);
  text(histograms, "visible centroid (paper's)", {700, 25}, 0.5, kPaperColour);
  text(histograms, "round section (ours)", {960, 25}, 0.5, kOursColour);
  write_image(dir + "/error_distribution.png", histograms);

  const LocalizationGrid& g = run.config.grid;
  const int width = static_cast<int>(g.laterals_m.size()) * 56, height = static_cast<int>(g.distances_m.size()) * 56;
  cv::Mat grid(height + 130, 2 * width + 170, CV_8UC3, cv::Scalar(255, 255, 255));
  grid_panel(grid, {60, 70}, run, false);
  grid_panel(grid, {width + 140, 70}, run, true);
  text(grid, "mean 3-D error (cm) per drone position: rows distance ahead (m), columns lateral offset (m)", {20, 20},
       0.5);
  write_image(dir + "/error_grid.png", grid);
}

}  // namespace swoop
