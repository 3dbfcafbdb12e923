#pragma once
// YOLOv5-seg on either network engine: an ONNX export with a static input (export.py
// --include onnx --opset 12, without --dynamic; OpenCV 4.6 refuses dynamic
// shapes). Outputs: "output0" [1, N, 5 + classes + k] (box centre and size in
// input pixels, objectness, class scores, k mask coefficients) and "output1"
// [1, k, H/4, W/4] (mask prototypes). The frame is letterboxed into the input
// (aspect kept, grey bars), as YOLOv5 does.

#include <memory>
#include <string>
#include <vector>

#include "core/config_table.h"
#include "inference/network.h"
#include "segmentation/instance.h"

namespace swoop {

// The 80 COCO labels of YOLOv5 and detectron2, 0-based (person 0, bottle 39, teddy bear 77).
const std::vector<std::string>& coco80_labels();

struct YoloSegConfig {
  std::string model_path;        // .onnx
  int input_size_px = 640;       // the export's square input
  float score_threshold = 0.5f;  // objectness x class score
  float nms_iou = 0.45f;
  float mask_threshold = 0.5f;
  NetworkOptions network;
  std::vector<std::string> labels = coco80_labels();
};

// The "segmentation.yoloseg" section of the configuration.
const ConfigTable<YoloSegConfig>& yolo_seg_fields();

class YoloSegSegmenter {
 public:
  // Throws swoop::Error: file_not_found, unsupported_format (the engine cannot read it), invalid_config.
  explicit YoloSegSegmenter(const YoloSegConfig& config);
  // color_bgr: CV_8UC3. Throws swoop::Error(invalid_argument) for other images, corrupt_payload for outputs
  // without the layout above. Not thread-safe.
  std::vector<Instance> segment(const cv::Mat& color_bgr) const;
  const Network& network() const { return *net_; }

 private:
  YoloSegConfig config_;
  std::unique_ptr<Network> net_;
};

}  // namespace swoop
