#include "segmentation/mask_rcnn_segmenter.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/error.h"
#include "inference/opencv_network.h"
#include "segmentation/dnn_support.h"

namespace swoop {

const std::vector<std::string>& coco90_labels() {
  // The TF Object Detection API's 90 ids; "" marks the ids COCO leaves unused.
  static const std::vector<std::string> labels = {"person",
                                                  "bicycle",
                                                  "car",
                                                  "motorcycle",
                                                  "airplane",
                                                  "bus",
                                                  "train",
                                                  "truck",
                                                  "boat",
                                                  "traffic light",
                                                  "fire hydrant",
                                                  "",
                                                  "stop sign",
                                                  "parking meter",
                                                  "bench",
                                                  "bird",
                                                  "cat",
                                                  "dog",
                                                  "horse",
                                                  "sheep",
                                                  "cow",
                                                  "elephant",
                                                  "bear",
                                                  "zebra",
                                                  "giraffe",
                                                  "",
                                                  "backpack",
                                                  "umbrella",
                                                  "",
                                                  "",
                                                  "handbag",
                                                  "tie",
                                                  "suitcase",
                                                  "frisbee",
                                                  "skis",
                                                  "snowboard",
                                                  "sports ball",
                                                  "kite",
                                                  "baseball bat",
                                                  "baseball glove",
                                                  "skateboard",
                                                  "surfboard",
                                                  "tennis racket",
                                                  "bottle",
                                                  "",
                                                  "wine glass",
                                                  "cup",
                                                  "fork",
                                                  "knife",
                                                  "spoon",
                                                  "bowl",
                                                  "banana",
                                                  "apple",
                                                  "sandwich",
                                                  "orange",
                                                  "broccoli",
                                                  "carrot",
                                                  "hot dog",
                                                  "pizza",
                                                  "donut",
                                                  "cake",
                                                  "chair",
                                                  "couch",
                                                  "potted plant",
                                                  "bed",
                                                  "",
                                                  "dining table",
                                                  "",
                                                  "",
                                                  "toilet",
                                                  "",
                                                  "tv",
                                                  "laptop",
                                                  "mouse",
                                                  "remote",
                                                  "keyboard",
                                                  "cell phone",
                                                  "microwave",
                                                  "oven",
                                                  "toaster",
                                                  "sink",
                                                  "refrigerator",
                                                  "",
                                                  "book",
                                                  "clock",
                                                  "vase",
                                                  "scissors",
                                                  "teddy bear",
                                                  "hair drier",
                                                  "toothbrush"};
  return labels;
}

namespace {

cv::dnn::Net load_net(const MaskRcnnConfig& c) {
  const std::string graph = read_model_file(c.graph_path);
  const std::string weights = c.weights_path.empty() ? std::string() : read_model_file(c.weights_path);
  try {
    // Buffers rather than paths: the text graph may carry its weights and come without a .pb.
    return cv::dnn::readNetFromTensorflow(weights.empty() ? nullptr : weights.data(), weights.size(), graph.data(),
                                          graph.size());
  } catch (const cv::Exception& e) {
    throw Error(ErrorCode::unsupported_format, c.graph_path + ": OpenCV DNN cannot load this model: " + e.msg);
  }
}

}  // namespace

MaskRcnnSegmenter::MaskRcnnSegmenter(const MaskRcnnConfig& config) : config_(config), net_(load_net(config)) {
  if (!(config.score_threshold >= 0.0f && config.score_threshold <= 1.0f) ||
      !(config.mask_threshold >= 0.0f && config.mask_threshold <= 1.0f)) {
    throw Error(ErrorCode::invalid_config, "Mask R-CNN thresholds must lie in [0, 1]");
  }
  choose_opencv_compute(net_, config.compute);
}

std::vector<Instance> MaskRcnnSegmenter::segment(const cv::Mat& color_bgr) const {
  if (color_bgr.type() != CV_8UC3 || color_bgr.empty()) {
    throw Error(ErrorCode::invalid_argument, "Mask R-CNN takes a non-empty 8-bit 3-channel colour image");
  }
  const cv::Size input = config_.input_width_px > 0 && config_.input_height_px > 0
                             ? cv::Size(config_.input_width_px, config_.input_height_px)
                             : color_bgr.size();
  net_.setInput(cv::dnn::blobFromImage(color_bgr, 1.0, input, cv::Scalar(), /*swapRB=*/true, /*crop=*/false));
  std::vector<cv::Mat> outputs;
  try {
    net_.forward(outputs, std::vector<cv::String>{"detection_out_final", "detection_masks"});
  } catch (const cv::Exception& e) {
    throw Error(ErrorCode::corrupt_payload, "Mask R-CNN forward pass failed: " + e.msg);
  }
  return decode(outputs[0], outputs[1], color_bgr.size());
}

std::vector<Instance> MaskRcnnSegmenter::decode(const cv::Mat& detections, const cv::Mat& masks,
                                                const cv::Size& frame) const {
  if (detections.dims != 4 || detections.size[3] != 7 || masks.dims != 4 || masks.size[0] < detections.size[2]) {
    throw Error(ErrorCode::corrupt_payload,
                "Mask R-CNN outputs do not have the detection_out_final / "
                "detection_masks layout");
  }
  const int count = detections.size[2], classes = masks.size[1];
  const cv::Size mask_size(masks.size[3], masks.size[2]);
  const cv::Rect image(cv::Point(0, 0), frame);
  std::vector<Instance> instances;
  for (int i = 0; i < count; ++i) {
    const float* d = detections.ptr<float>(0, 0, i);
    const int class_id = static_cast<int>(d[1]);
    if (d[2] <= config_.score_threshold || class_id < 0 || class_id >= classes) continue;
    const double w = frame.width, h = frame.height;
    const cv::Rect box =
        cv::Rect(cv::Point(cvRound(d[3] * w), cvRound(d[4] * h)), cv::Point(cvRound(d[5] * w), cvRound(d[6] * h))) &
        image;
    if (box.area() == 0) continue;
    const cv::Mat low(mask_size, CV_32F, const_cast<float*>(masks.ptr<float>(i, class_id)));
    cv::Mat resized;
    cv::resize(low, resized, box.size(), 0, 0, cv::INTER_LINEAR);
    Instance inst;
    inst.class_id = class_id;
    inst.class_name = class_id < static_cast<int>(config_.labels.size()) && !config_.labels[class_id].empty()
                          ? config_.labels[class_id]
                          : "class_" + std::to_string(class_id);
    inst.score = d[2];
    inst.mask = cv::Mat::zeros(frame, CV_8UC1);
    cv::Mat inside = inst.mask(box);
    inside.setTo(255, resized > config_.mask_threshold);
    if (cv::countNonZero(inside) == 0) continue;
    inst.box_px = cv::boundingRect(inst.mask);
    inst.detection_box_px = box;
    instances.push_back(std::move(inst));
  }
  return instances;
}

void assign_median_depth(std::vector<Instance>& instances, const cv::Mat& depth, double depth_scale_m_per_unit) {
  for (Instance& inst : instances) inst.median_depth_m = mask_median_depth_m(inst.mask, depth, depth_scale_m_per_unit);
}

const ConfigTable<MaskRcnnConfig>& mask_rcnn_fields() {
  static const ConfigTable<MaskRcnnConfig> table = [] {
    ConfigTable<MaskRcnnConfig> t;
    t.value("graph_path", "", "OpenCV text graph of the TF Mask R-CNN (.pbtxt)", &MaskRcnnConfig::graph_path)
        .value("weights_path", "", "its frozen graph (frozen_inference_graph.pb)", &MaskRcnnConfig::weights_path)
        .value("score_threshold", "", "least detection score", &MaskRcnnConfig::score_threshold, Bound::fraction)
        .value("mask_threshold", "", "a mask pixel's least probability", &MaskRcnnConfig::mask_threshold,
               Bound::fraction)
        .value("input_width_px", "px", "the network's input (0: the frame's own size)", &MaskRcnnConfig::input_width_px,
               Bound::non_negative)
        .value("input_height_px", "px", "likewise", &MaskRcnnConfig::input_height_px, Bound::non_negative);
    return t;
  }();
  return table;
}

}  // namespace swoop
