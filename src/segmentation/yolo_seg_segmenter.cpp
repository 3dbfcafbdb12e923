#include "segmentation/yolo_seg_segmenter.h"

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "segmentation/dnn_support.h"
#include "segmentation/mask_rcnn_segmenter.h"

namespace swoop {

const std::vector<std::string>& coco80_labels() {
  static const std::vector<std::string> labels = [] {
    std::vector<std::string> out;
    for (const std::string& name : coco90_labels()) {
      if (!name.empty()) out.push_back(name);
    }
    return out;
  }();
  return labels;
}

YoloSegSegmenter::YoloSegSegmenter(const YoloSegConfig& config) : config_(config) {
  if (!(config.score_threshold >= 0.0f && config.score_threshold <= 1.0f) ||
      !(config.mask_threshold >= 0.0f && config.mask_threshold <= 1.0f) || config.input_size_px < 32) {
    throw Error(ErrorCode::invalid_config, "YOLOv5-seg thresholds must lie in [0, 1] and the input be >= 32 px");
  }
  net_ = load_network(config.model_path, config.network);
}

std::vector<Instance> YoloSegSegmenter::segment(const cv::Mat& color_bgr) const {
  if (color_bgr.type() != CV_8UC3 || color_bgr.empty()) {
    throw Error(ErrorCode::invalid_argument, "YOLOv5-seg takes a non-empty 8-bit 3-channel colour image");
  }
  const int size = config_.input_size_px;
  const Letterbox l = letterbox(color_bgr, size, LetterboxPlacement::centre);
  const Tensor input = image_tensor(l.image, 1.0 / 255.0, true);
  const std::vector<Tensor> out = net_->run({{"", &input}}, {"output0", "output1"});
  const std::vector<std::int64_t>& det = out[0].shape;
  const std::vector<std::int64_t>& proto = out[1].shape;
  const int classes = static_cast<int>(config_.labels.size());
  if (det.size() != 3 || proto.size() != 4 || det[2] != 5 + classes + proto[1]) {
    throw Error(ErrorCode::corrupt_payload, "YOLOv5-seg outputs " + shape_text(det) + " and " + shape_text(proto) +
                                                " do not have the output0 / output1 layout for " +
                                                std::to_string(classes) + " classes");
  }
  const int k = static_cast<int>(proto[1]), ph = static_cast<int>(proto[2]), pw = static_cast<int>(proto[3]);
  const cv::Mat rows(static_cast<int>(det[1]), static_cast<int>(det[2]), CV_32F, const_cast<float*>(out[0].data()));
  const cv::Mat protos(k, ph * pw, CV_32F, const_cast<float*>(out[1].data()));
  std::vector<Instance> instances;
  for (const ScoredBox& c : suppress_per_class(score_rows(rows, classes, config_.score_threshold), config_.nms_iou)) {
    // Mask logits over the prototype grid, up to the input, back through the letterbox to the frame.
    cv::Mat logits = rows.row(c.row).colRange(5 + classes, 5 + classes + k) * protos;
    cv::Mat low = logits.reshape(1, ph), mask_input, mask_frame;
    cv::exp(-low, low);
    low = 1.0 / (1.0 + low);
    cv::resize(low, mask_input, cv::Size(size, size), 0, 0, cv::INTER_LINEAR);
    cv::resize(mask_input(l.content), mask_frame, color_bgr.size(), 0, 0, cv::INTER_LINEAR);
    const cv::Rect box = l.to_frame(c.box, color_bgr.size());
    if (box.area() == 0) continue;
    Instance inst;
    inst.class_id = c.class_id;
    inst.class_name = config_.labels[static_cast<std::size_t>(c.class_id)];
    inst.score = c.score;
    inst.mask = cv::Mat::zeros(color_bgr.size(), CV_8UC1);
    inst.mask(box).setTo(255, mask_frame(box) > config_.mask_threshold);
    if (cv::countNonZero(inst.mask) == 0) continue;
    inst.box_px = cv::boundingRect(inst.mask);
    inst.detection_box_px = box;
    instances.push_back(std::move(inst));
  }
  return instances;
}

const ConfigTable<YoloSegConfig>& yolo_seg_fields() {
  static const ConfigTable<YoloSegConfig> table = [] {
    ConfigTable<YoloSegConfig> t;
    t.value("model_path", "", "YOLOv5-seg ONNX export with a static input (.onnx)", &YoloSegConfig::model_path)
        .value("input_size_px", "px", "its square input", &YoloSegConfig::input_size_px, Bound::positive)
        .value("score_threshold", "", "least objectness x class score", &YoloSegConfig::score_threshold,
               Bound::fraction)
        .value("nms_iou", "", "non-maximum suppression's overlap", &YoloSegConfig::nms_iou, Bound::fraction)
        .value("mask_threshold", "", "a mask pixel's least probability", &YoloSegConfig::mask_threshold,
               Bound::fraction);
    return t;
  }();
  return table;
}

}  // namespace swoop
