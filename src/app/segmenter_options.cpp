#include "app/segmenter_options.h"

namespace swoop::app {

void add_segmenter_options(CLI::App* cmd, ConfigOptions& o, const std::string& segment_help) {
  cmd->add_option_function<std::string>(
      "--segment", [&o](const std::string& name) { o.given("segmentation.segmenter", name, json_or_string); },
      segment_help);
  const auto setting = [&](const char* flag, const char* path) { add_setting_option(cmd, o, flag, path); };
  setting("--target-class", "vision.target_class");
  setting("--target-policy", "vision.target_policy");
  setting("--maskrcnn-graph", "segmentation.maskrcnn.graph_path");
  setting("--maskrcnn-weights", "segmentation.maskrcnn.weights_path");
  setting("--yoloseg-model", "segmentation.yoloseg.model_path");
  setting("--yoloseg-input", "segmentation.yoloseg.input_size_px");
  setting("--yolox-model", "segmentation.yolox.model_path");
  setting("--yolox-input", "segmentation.yolox.input_size_px");
  setting("--yolox-score", "segmentation.yolox.score_threshold");
  setting("--yolox-nms", "segmentation.yolox.nms_iou");
  setting("--yolox-threads", "segmentation.yolox.threads");
  setting("--compute", "segmentation.compute");
  setting("--masks", "segmentation.masks");
  add_setting_switch(cmd, o, "--yolox-tiles", "segmentation.yolox.passes.tiles");
}

}  // namespace swoop::app
