// `swoop bench --segmenters`: milliseconds per frame of each segmentation backend on the real colour frames,
// side by side in one run (the backends take turns frame by frame), and how well each one's best instance
// matches the exact object masks where a frame has one.

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "app/bench_support.h"
#include "core/error.h"
#include "io/real_data.h"
#include "segmentation/segmenter.h"

namespace swoop::app {

namespace {

struct BackendRow {
  std::string name;
  std::unique_ptr<Segmenter> segmenter;
  std::vector<double> ms;
  std::vector<double> best_iou;  // per frame with an exact mask
};

// Each network on every engine this build and machine can run it on, ONNX Runtime first.
std::vector<Engine> engines() {
  if (onnxruntime_availability().available) return {Engine::onnxruntime, Engine::opencv};
  return {Engine::opencv};
}

std::vector<BackendRow> backends(const SegmenterModels& models) {
  std::vector<BackendRow> rows;
  const auto add = [&](const std::string& name, const SegmenterConfig& c) {
    rows.push_back({name, make_segmenter(c), {}, {}});
  };
  SegmenterConfig geometric;
  add("geometric", geometric);
  geometric.colour_split.enabled = false;
  add("geometric, depth only", geometric);
  for (Engine engine : engines()) {
    // ONNX Runtime keeps the export's static 416; OpenCV DNN also runs it at 320.
    for (int size : engine == Engine::opencv ? std::vector<int>{320, 416} : std::vector<int>{416}) {
      SegmenterConfig yolox;
      yolox.kind = SegmenterKind::yolox;
      yolox.yolox.model_path = models.yolox;
      yolox.yolox.input_size_px = size;
      yolox.yolox.network.engine = engine;
      if (std::filesystem::exists(yolox_model_path(yolox.yolox))) {
        add("yolox " + std::to_string(size) + " " + kEngineNames.name(engine), yolox);
      }
    }
    if (!models.yoloseg.empty()) {
      SegmenterConfig yoloseg;
      yoloseg.kind = SegmenterKind::yoloseg;
      yoloseg.yoloseg.model_path = models.yoloseg;
      yoloseg.yoloseg.network.engine = engine;
      add("yoloseg 640 " + kEngineNames.name(engine), yoloseg);
    }
  }
  if (!models.maskrcnn_graph.empty()) {
    SegmenterConfig maskrcnn;
    maskrcnn.kind = SegmenterKind::maskrcnn;
    maskrcnn.maskrcnn.graph_path = models.maskrcnn_graph;
    maskrcnn.maskrcnn.weights_path = models.maskrcnn_weights;
    add("maskrcnn opencv", maskrcnn);
  }
  return rows;
}

// The YOLOX detector alone (letterbox, forward pass, decoding) on each engine: what the engine itself costs.
void print_detector_table(const std::vector<RealFrame>& frames, int repeat, const SegmenterModels& models,
                          nlohmann::json& out) {
  struct Row {
    Engine engine;
    std::unique_ptr<YoloxDetector> detector;
    std::vector<double> ms;
  };
  std::vector<Row> rows;
  for (Engine engine : engines()) {
    YoloxConfig c;
    c.model_path = models.yolox;
    c.network.engine = engine;
    if (!std::filesystem::exists(yolox_model_path(c))) return;
    rows.push_back({engine, std::make_unique<YoloxDetector>(c), {}});
  }
  for (const RealFrame& f : frames) {
    for (Row& row : rows) row.detector->detect(f.color_bgr);  // the warm-up
    for (int r = 0; r < repeat; ++r) {
      for (Row& row : rows) row.ms.push_back(time_ms([&] { return row.detector->detect(f.color_bgr).size(); }));
    }
  }
  const double first_ms = median(rows.front().ms);
  std::cout << "\n  YOLOX-Nano 416 detector alone   median ms    p95 ms   x " << kEngineNames.name(rows.front().engine)
            << "\n";
  for (const Row& row : rows) {
    const std::string name = row.detector->network().engine_version() + " on " + row.detector->network().compute();
    std::cout << "  " << std::left << std::setw(30) << name << std::right << std::fixed << std::setprecision(1)
              << std::setw(11) << median(row.ms) << std::setw(10) << quantile(row.ms, 0.95) << std::setw(8)
              << std::setprecision(2) << median(row.ms) / first_ms << "\n";
    out.push_back({{"engine", row.detector->network().engine_version()},
                   {"median_ms", median(row.ms)},
                   {"p95_ms", quantile(row.ms, 0.95)}});
  }
  if (rows.size() == 1) std::cout << "  (" << onnxruntime_availability().why_not << ")\n";
}

}  // namespace

void run_segmenter_bench(const std::string& data_dir, int repeat, const SegmenterModels& models,
                         const std::string& json_path) {
  std::vector<RealFrame> frames;
  for (const RealFrameFiles& files : real_rgbd_frames(data_dir)) {
    if (!files.color.empty()) frames.push_back(load_real_frame(files));
  }
  if (frames.empty()) throw Error(ErrorCode::file_not_found, data_dir + ": no RGB-D frames with colour found");
  std::vector<BackendRow> rows = backends(models);
  std::cout << "swoop bench --segmenters: " << frames.size() << " real frame(s) from " << data_dir << ", " << repeat
            << " runs each, OpenCV's " << cv::getNumThreads() << " thread(s), ONNX Runtime's default; backends take "
            << "turns\n";
  for (const RealFrame& f : frames) {
    const auto segment = [&](BackendRow& row) {
      return row.segmenter->segment(f.color_bgr, f.depth, f.files.intrinsics);
    };
    for (BackendRow& row : rows) {
      const auto instances = segment(row);  // the warm-up
      if (f.has_object_mask()) row.best_iou.push_back(best_mask_iou(instances, f.mask));
    }
    for (int r = 0; r < repeat; ++r) {
      for (BackendRow& row : rows) row.ms.push_back(time_ms([&] { return segment(row).size(); }));
    }
  }
  const double geometric_ms = median(rows.front().ms);
  std::cout
      << "\n  backend              median ms    p95 ms   x geometric   best IoU with the exact masks (per frame)\n";
  nlohmann::json out = nlohmann::json::array();
  for (const BackendRow& row : rows) {
    std::cout << "  " << std::left << std::setw(20) << row.name << std::right << std::fixed << std::setprecision(1)
              << std::setw(10) << median(row.ms) << std::setw(10) << quantile(row.ms, 0.95) << std::setw(12)
              << median(row.ms) / geometric_ms << "   " << std::setprecision(2);
    for (double iou : row.best_iou) std::cout << " " << iou;
    std::cout << "\n";
    out.push_back({{"backend", row.name},
                   {"median_ms", median(row.ms)},
                   {"p95_ms", quantile(row.ms, 0.95)},
                   {"best_iou_per_masked_frame", row.best_iou}});
  }
  nlohmann::json detector = nlohmann::json::array();
  print_detector_table(frames, repeat, models, detector);
  if (rows.size() == 1) {
    YoloxConfig yolox;
    yolox.model_path = models.yolox;
    std::cout << "  (no YOLOX model at " << yolox_model_path(yolox) << ")\n";
  }
  if (!json_path.empty()) {
    std::ofstream file(json_path);
    file << nlohmann::json{{"data_dir", data_dir}, {"repeat", repeat}, {"backends", out}, {"yolox_detector", detector}}
                .dump(2)
         << "\n";
    if (!file) throw Error(ErrorCode::unreadable_file, json_path + ": cannot write");
  }
}

}  // namespace swoop::app
