#include "segmentation/yolox_detector.h"

#include <filesystem>

#include "core/error.h"
#include "segmentation/dnn_support.h"
#include "segmentation/yolo_seg_segmenter.h"

namespace swoop {

namespace {

constexpr int kStrides[] = {8, 16, 32};

// Grid offsets and log sizes to centre and size in input pixels, in place, stride by stride as YOLOX's
// demo_postprocess does. False when the row count is not that of the three grids.
bool decode_grids(cv::Mat& rows, int size) {
  int r = 0;
  for (int stride : kStrides) {
    const int cells = size / stride;
    for (int gy = 0; gy < cells; ++gy) {
      for (int gx = 0; gx < cells; ++gx, ++r) {
        if (r >= rows.rows) return false;
        float* p = rows.ptr<float>(r);
        p[0] = (p[0] + static_cast<float>(gx)) * static_cast<float>(stride);
        p[1] = (p[1] + static_cast<float>(gy)) * static_cast<float>(stride);
        p[2] = std::exp(p[2]) * static_cast<float>(stride);
        p[3] = std::exp(p[3]) * static_cast<float>(stride);
      }
    }
  }
  return r == rows.rows;
}

}  // namespace

std::string yolox_model_path(const YoloxConfig& config) {
  if (!config.model_path.empty()) return config.model_path;
  return (std::filesystem::path(default_model_dir()) / "yolox_nano" / "yolox_nano.onnx").string();
}

void validate(const YoloxConfig& config) {
  if (!(config.score_threshold >= 0.0f && config.score_threshold <= 1.0f) ||
      !(config.nms_iou >= 0.0f && config.nms_iou <= 1.0f)) {
    throw Error(ErrorCode::invalid_config, "YOLOX score_threshold and nms_iou must lie in [0, 1]");
  }
  if (config.input_size_px < 32 || config.input_size_px % 32 != 0) {
    throw Error(ErrorCode::invalid_config,
                "YOLOX input_size_px must be a positive multiple of 32, not " + std::to_string(config.input_size_px));
  }
  if (config.network.threads < 0) {
    throw Error(ErrorCode::invalid_config, "YOLOX threads must be >= 0 (0: the engine's choice)");
  }
}

YoloxDetector::YoloxDetector(const YoloxConfig& config) : config_(config) {
  if (config_.labels.empty()) config_.labels = coco80_labels();
  validate(config);
  config_.model_path = yolox_model_path(config);
  net_ = load_network(config_.model_path, config.network);
  // ONNX Runtime keeps an export's static size (OpenCV DNN reshapes the network to any multiple of 32).
  const int declared = declared_input_size(*net_);
  if (declared > 0 && declared != config.input_size_px) {
    throw Error(ErrorCode::invalid_config, config_.model_path + " takes " + std::to_string(declared) + " x " +
                                               std::to_string(declared) + " px inputs, not the " +
                                               std::to_string(config.input_size_px) +
                                               " of segmentation.yolox.input_size_px");
  }
}

std::vector<Detection> YoloxDetector::detect(const cv::Mat& color_bgr) const {
  if (color_bgr.type() != CV_8UC3 || color_bgr.empty()) {
    throw Error(ErrorCode::invalid_argument, "YOLOX takes a non-empty 8-bit 3-channel colour image");
  }
  const int size = config_.input_size_px;
  const Letterbox l = letterbox(color_bgr, size, LetterboxPlacement::top_left);
  const Tensor input = image_tensor(l.image, 1.0, false);
  Tensor out = net_->run({{"", &input}}, {}).front();
  const int classes = static_cast<int>(config_.labels.size());
  if (out.shape.size() != 3 || out.shape[0] != 1 || out.shape[2] != 5 + classes) {
    throw Error(ErrorCode::corrupt_payload, "YOLOX output is " + shape_text(out.shape) + ", not [1, N, " +
                                                std::to_string(5 + classes) + "] for " + std::to_string(classes) +
                                                " classes");
  }
  cv::Mat rows(static_cast<int>(out.shape[1]), static_cast<int>(out.shape[2]), CV_32F, out.data());
  if (!decode_grids(rows, size)) {
    throw Error(ErrorCode::corrupt_payload, "YOLOX output has " + std::to_string(rows.rows) +
                                                " rows, not those of the stride 8, 16 and 32 grids of a " +
                                                std::to_string(size) + " px input");
  }
  std::vector<Detection> detections;
  for (const ScoredBox& c : suppress_per_class(score_rows(rows, classes, config_.score_threshold), config_.nms_iou)) {
    const cv::Rect box = l.to_frame(c.box, color_bgr.size());
    if (box.area() == 0) continue;
    detections.push_back({config_.labels[static_cast<std::size_t>(c.class_id)], c.class_id, c.score, box});
  }
  return detections;
}

const ConfigTable<YoloxConfig>& yolox_fields() {
  static const ConfigTable<YoloxConfig> table = [] {
    ConfigTable<YoloxConfig> t;
    t.value("model_path", "", "YOLOX ONNX export (empty: yolox_nano/yolox_nano.onnx in the model folder)",
            &YoloxConfig::model_path)
        .value("input_size_px", "px", "its square input, a multiple of 32 (Nano and Tiny: 416, S and up: 640)",
               &YoloxConfig::input_size_px, Bound::positive)
        .value("score_threshold", "", "least objectness x class score", &YoloxConfig::score_threshold, Bound::fraction)
        .value("nms_iou", "", "per-class non-maximum suppression's overlap", &YoloxConfig::nms_iou, Bound::fraction)
        .value(
            "threads", "", "the network's threads (0: the engine's choice; OpenCV's are process-wide)",
            [](auto& c) -> auto& { return c.network.threads; }, Bound::non_negative)
        .section("passes", detection_passes_fields(), "more passes for small, far objects: tiles and the zoom",
                 &YoloxConfig::passes)
        .check([](const YoloxConfig& c) {
          if (c.input_size_px % 32 != 0) throw std::invalid_argument("input_size_px must be a multiple of 32");
        });
    return t;
  }();
  return table;
}

}  // namespace swoop
