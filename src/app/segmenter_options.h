#pragma once
// The segmentation options `swoop plan` and `swoop vision` share.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "segmentation/segmenter.h"

namespace swoop::app {

struct SegmenterOptions {
  std::string segmenter;  // a kSegmenterNames name; empty: none given
  std::string target_class, target_policy, maskrcnn_graph, maskrcnn_weights, yoloseg_model;
  int yoloseg_input_px = 640;
  std::string compute = "cpu";
  std::vector<std::function<void(YoloxConfig&)>> yolox_overrides;  // the --yolox-* flags given

  // The file's YOLOX settings with the flags' over them. Throws swoop::Error(invalid_argument) for an unknown
  // segmenter name.
  SegmenterConfig config(const YoloxConfig& yolox_from_file = {}) const;
};

void add_segmenter_options(CLI::App* cmd, SegmenterOptions& options, const std::string& segment_help);

}  // namespace swoop::app
