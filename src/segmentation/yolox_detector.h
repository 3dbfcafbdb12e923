#pragma once
// YOLOX (Megvii) on either network engine: any ONNX export of the official repository
// with a static square input (yolox_nano.onnx, yolox_tiny.onnx, yolox_s.onnx of
// the YOLOX release). Input "images" [1, 3, S, S]: BGR, 0..255, no
// normalisation, the frame letterboxed into the top-left corner. Output [1, N, 5
// + classes] over the anchor points of strides 8, 16 and 32 (N = sum (S /
// stride)^2): grid offsets and log sizes, objectness and class scores (sigmoids).

#include <memory>
#include <string>
#include <vector>

#include "core/config_table.h"
#include "inference/network.h"
#include "segmentation/detection.h"
#include "segmentation/detection_passes_config.h"

namespace swoop {

struct YoloxConfig {
  std::string model_path;           // .onnx; empty: yolox_nano/yolox_nano.onnx in default_model_dir()
  int input_size_px = 416;          // a multiple of 32 (YOLOX-Nano and -Tiny are trained at 416, -S and up at 640)
  float score_threshold = 0.3f;     // objectness x class score
  float nms_iou = 0.45f;            // per class
  NetworkOptions network;           // engine, compute and threads
  DetectionPassesConfig passes;     // tiles and zoom (detection_passes.h: run by the segmenters, not detect())
  std::vector<std::string> labels;  // empty: COCO's 80
};

// The "segmentation.yolox" section of the configuration.
const ConfigTable<YoloxConfig>& yolox_fields();

// Throws swoop::Error(invalid_config) naming the first setting out of range.
void validate(const YoloxConfig& config);
// The config's model path, or the default one when it is empty.
std::string yolox_model_path(const YoloxConfig& config);

class YoloxDetector {
 public:
  // Throws swoop::Error: file_not_found, unsupported_format (the engine cannot read it), invalid_config (settings
  // out of range, an engine this build lacks, an input size other than the one the export declares).
  explicit YoloxDetector(const YoloxConfig& config);
  // color_bgr: CV_8UC3. Highest score first. Throws swoop::Error(invalid_argument) for other images,
  // corrupt_payload for a network whose output is not the layout above. Not thread-safe.
  std::vector<Detection> detect(const cv::Mat& color_bgr) const;

  const YoloxConfig& config() const { return config_; }
  const Network& network() const { return *net_; }

 private:
  YoloxConfig config_;
  std::unique_ptr<Network> net_;  // run() mutates the engine's buffers
};

}  // namespace swoop
