#include "app/segmenter_options.h"

#include "app/commands.h"

namespace swoop::app {

SegmenterConfig SegmenterOptions::config(const YoloxConfig& yolox_from_file) const {
  SegmenterConfig config;
  config.yolox = yolox_from_file;
  config.yolox.compute = compute;
  for (const auto& apply : yolox_overrides) apply(config.yolox);
  config.kind = parse_or_fail([&] { return kSegmenterNames.parse(segmenter); });
  config.maskrcnn.graph_path = maskrcnn_graph;
  config.maskrcnn.weights_path = maskrcnn_weights;
  config.maskrcnn.compute = compute;
  config.yoloseg.model_path = yoloseg_model;
  config.yoloseg.input_size_px = yoloseg_input_px;
  config.yoloseg.compute = compute;
  return config;
}

void add_segmenter_options(CLI::App* cmd, SegmenterOptions& o, const std::string& segment_help) {
  cmd->add_option("--segment", o.segmenter, segment_help);
  cmd->add_option("--target-class", o.target_class,
                  "plan on an instance of this class (COCO name for maskrcnn; any when empty)");
  cmd->add_option("--target-policy", o.target_policy,
                  "which instance is the target: highest_score (default), nearest, largest or first");
  cmd->add_option("--maskrcnn-graph", o.maskrcnn_graph, "OpenCV text graph of the TF Mask R-CNN (.pbtxt)");
  cmd->add_option("--maskrcnn-weights", o.maskrcnn_weights, "its frozen graph (frozen_inference_graph.pb)");
  cmd->add_option("--yoloseg-model", o.yoloseg_model, "YOLOv5-seg ONNX export with a static input (.onnx)");
  cmd->add_option("--yoloseg-input", o.yoloseg_input_px, "its square input size (px)")->capture_default_str();
  const auto yolox = [&](const char* name, auto member, const char* help) {
    using Value = std::remove_reference_t<decltype(YoloxConfig{}.*member)>;
    cmd->add_option_function<Value>(
        name,
        [&o, member](const Value& v) { o.yolox_overrides.push_back([member, v](YoloxConfig& c) { c.*member = v; }); },
        help);
  };
  yolox("--yolox-model", &YoloxConfig::model_path,
        "YOLOX ONNX export (default: yolox_nano/yolox_nano.onnx in $SWOOP_MODEL_DIR or ../shared/models)");
  yolox("--yolox-input", &YoloxConfig::input_size_px, "its square input (px, a multiple of 32; default 416)");
  yolox("--yolox-score", &YoloxConfig::score_threshold, "least objectness x class score (default 0.3)");
  yolox("--yolox-nms", &YoloxConfig::nms_iou, "per-class NMS overlap (IoU, default 0.45)");
  yolox("--yolox-threads", &YoloxConfig::threads, "OpenCV threads for the network (default 0: OpenCV's choice)");
  cmd->add_option("--compute", o.compute, "where the network runs: cpu, opencl or cuda")->capture_default_str();
}

}  // namespace swoop::app
