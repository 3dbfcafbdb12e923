// `swoop bench --range`: how far away the named object is still found and planned on, on a real frame seen from
// farther and farther (sim/farther_view.h), with the detector's whole-frame pass alone, with tiles, and with the
// zoom on a track held from the frame before; the time per frame of each, in the same run.

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <opencv2/imgproc.hpp>

#include "app/bench_support.h"
#include "core/error.h"
#include "io/real_data.h"
#include "sim/farther_view.h"
#include "vision/perception.h"

namespace swoop::app {

namespace {

struct Mode {
  std::string name;
  DetectionPassesConfig passes;
  bool keep_track = false;  // one Perception over the whole sequence: the track carries from frame to frame
};

std::vector<Mode> modes() {
  DetectionPassesConfig none;
  none.zoom = false;
  DetectionPassesConfig tiles = none;
  tiles.tiles = true;
  DetectionPassesConfig zoom;
  return {{"default", none, false}, {"tiles", tiles, false}, {"zoom", zoom, true}};
}

// What one mode made of one view: the bottle found (its mask on the truth), a plan, or what went wrong.
struct Outcome {
  std::string cell;
  bool seen = false;  // the detector saw it: planned on, or refused for a named reason (no depth in range)
  bool found = false, wrong = false;
  double ms = 0.0;
};

// A detection of the class over the object, refused as a target: why (no depth in range, a mask problem).
std::string refused_detection(const FramePerception& p, const std::string& class_name, const cv::Mat& truth) {
  const cv::Rect object = cv::boundingRect(truth);
  for (const Instance& i : p.instances) {
    if (i.class_name != class_name || !i.detection_box_px) continue;
    const cv::Rect& b = *i.detection_box_px;
    if ((b & object).area() < 0.3 * (b | object).area()) continue;
    const std::string why = target_refusal(i, class_name, {});
    if (why.rfind("no object in the depth", 0) == 0) return "seen, no depth in range";
    return "seen, refused: " + why.substr(0, why.find(" ("));
  }
  return "";
}

Outcome judge(const FramePerception& p, const std::string& class_name, const cv::Mat& truth) {
  Outcome o;
  o.ms = p.segment_ms + p.plan_ms;
  const Instance* target = p.target_instance();
  if (!target) {
    o.cell = refused_detection(p, class_name, truth);
    o.seen = !o.cell.empty();
    if (!o.seen) o.cell = "not found";
    return o;
  }
  const double iou = mask_iou(target->mask, truth);
  o.wrong = iou < 0.3;
  o.found = o.seen = iou >= 0.5;
  o.cell = o.wrong ? "WRONG OBJECT" : o.found ? (p.usable() ? "found, plan" : "found, refused") : "partly";
  if (!o.wrong && !p.usable()) o.cell += " (" + p.reason.substr(0, p.reason.find(':')) + ")";
  return o;
}

PerceptionConfig config_for(const Mode& m, const std::string& class_name) {
  PerceptionConfig c;
  c.segmenter.kind = SegmenterKind::yolox;
  c.segmenter.masks = InstanceMasks::depth;
  c.segmenter.yolox.passes = m.passes;
  c.target.class_name = class_name;
  return c;
}

}  // namespace

void run_range_bench(const std::string& data_dir, int repeat, const std::string& json_path) {
  const std::string frame_name = "mustard", class_name = "bottle";
  const auto frames = real_masked_frames(data_dir);
  const auto files = std::find_if(frames.begin(), frames.end(), [&](const auto& f) { return f.name == frame_name; });
  if (files == frames.end()) throw Error(ErrorCode::file_not_found, data_dir + ": no " + frame_name + " frame");
  const RealFrame frame = load_real_frame(*files);
  const CameraIntrinsics& k = files->intrinsics;
  const double width_px = cv::boundingRect(frame.mask).width;
  const double depth_m = mask_median_depth_m(frame.mask, frame.depth, k.depth_scale_m_per_unit);
  std::cout << "swoop bench --range: the " << frame_name << " frame of " << data_dir << " seen from farther (the "
            << class_name << " " << width_px << " px wide at " << std::setprecision(2) << depth_m
            << " m), YOLOX-Nano 416 with --target-class " << class_name << ", masks from depth; " << repeat
            << " runs per view\n";
  const std::vector<double> widths = {133, 80, 53, 40, 33, 27, 22, 18, 15, 12, 10};
  const std::vector<Mode> all = modes();
  std::vector<std::unique_ptr<Perception>> tracked;
  for (const Mode& m : all) tracked.push_back(std::make_unique<Perception>(config_for(m, class_name)));
  std::vector<std::vector<double>> ms(all.size());
  std::vector<int> wrong(all.size(), 0);
  std::vector<double> smallest(all.size(), 0.0), smallest_seen(all.size(), 0.0);
  nlohmann::json rows = nlohmann::json::array();
  std::cout << "\n  width px  distance m  " << std::left;
  for (const Mode& m : all) std::cout << std::setw(26) << m.name;
  std::cout << std::right << "\n";
  for (double w : widths) {
    const double factor = std::max(1.0, width_px / w);
    const FartherView view = seen_farther(frame.color_bgr, frame.depth, frame.mask, k, factor);
    const int seen_px = cv::boundingRect(view.mask).width;
    std::cout << "  " << std::setw(8) << seen_px << std::setw(12) << std::fixed << std::setprecision(2)
              << depth_m * factor << "  " << std::left;
    nlohmann::json row{{"width_px", seen_px}, {"distance_m", depth_m * factor}};
    for (std::size_t i = 0; i < all.size(); ++i) {
      // Without a track, each view is a first sight: a fresh Perception.
      Perception fresh(config_for(all[i], class_name));
      Perception& p = all[i].keep_track ? *tracked[i] : fresh;
      Outcome o;
      for (int r = 0; r < repeat; ++r) {
        o = judge(p.run(view.color_bgr, view.depth, k, DronePose{}), class_name, view.mask);
        ms[i].push_back(o.ms);
      }
      wrong[i] += o.wrong;
      if (o.found) smallest[i] = seen_px;
      if (o.seen) smallest_seen[i] = seen_px;
      std::cout << std::setw(26) << o.cell;
      row[all[i].name] = o.cell;
    }
    std::cout << std::right << "\n";
    rows.push_back(row);
  }
  const auto px = [](double w) { return w > 0 ? std::to_string(static_cast<int>(w)) + " px" : std::string("-"); };
  std::cout << "\n  mode      smallest seen   smallest planned on   median ms per frame   wrong objects planned on\n";
  nlohmann::json summary = nlohmann::json::array();
  for (std::size_t i = 0; i < all.size(); ++i) {
    std::cout << "  " << std::left << std::setw(10) << all[i].name << std::right << std::setw(13)
              << px(smallest_seen[i]) << std::setw(22) << px(smallest[i]) << std::setw(22) << std::setprecision(1)
              << median(ms[i]) << std::setw(27) << wrong[i] << "\n";
    summary.push_back({{"mode", all[i].name},
                       {"smallest_width_seen_px", smallest_seen[i]},
                       {"smallest_width_planned_px", smallest[i]},
                       {"median_ms", median(ms[i])},
                       {"wrong_objects", wrong[i]}});
  }
  std::cout << "  (no depth in range: the detector saw it past the depth range, " << std::setprecision(1)
            << PerceptionConfig{}.segmenter.geometric.depth_range.max_m << " m, the original's)\n";
  if (!json_path.empty()) {
    std::ofstream file(json_path);
    file << nlohmann::json{{"frame", frame_name}, {"views", rows}, {"modes", summary}}.dump(2) << "\n";
    if (!file) throw Error(ErrorCode::unreadable_file, json_path + ": cannot write");
  }
}

}  // namespace swoop::app
