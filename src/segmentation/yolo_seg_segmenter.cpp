#include "segmentation/yolo_seg_segmenter.h"

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "segmentation/dnn_support.h"
#include "segmentation/mask_rcnn_segmenter.h"

namespace swoop {

namespace {

// Where the frame lands inside the square network input.
struct Letterbox {
  double scale = 1.0;
  cv::Point2d offset;
  cv::Mat image;  // the network input, CV_8UC3
};

Letterbox letterbox(const cv::Mat& frame, int size) {
  Letterbox l;
  l.scale = std::min(static_cast<double>(size) / frame.cols, static_cast<double>(size) / frame.rows);
  const cv::Size scaled(cvRound(frame.cols * l.scale), cvRound(frame.rows * l.scale));
  l.offset = {(size - scaled.width) / 2.0, (size - scaled.height) / 2.0};
  l.image = cv::Mat(size, size, CV_8UC3, cv::Scalar(114, 114, 114));
  cv::Mat resized;
  cv::resize(frame, resized, scaled, 0, 0, cv::INTER_LINEAR);
  resized.copyTo(l.image(cv::Rect(cvRound(l.offset.x), cvRound(l.offset.y), scaled.width, scaled.height)));
  return l;
}

struct Candidate {
  cv::Rect2d box_input;  // input pixels
  int class_id;
  float score;
  int row;
};

std::vector<Candidate> candidates(const cv::Mat& rows, int classes, float threshold) {
  std::vector<Candidate> out;
  for (int r = 0; r < rows.rows; ++r) {
    const float* p = rows.ptr<float>(r);
    const float* best = std::max_element(p + 5, p + 5 + classes);
    const float score = p[4] * *best;
    if (score < threshold) continue;
    out.push_back(
        {cv::Rect2d(p[0] - p[2] / 2, p[1] - p[3] / 2, p[2], p[3]), static_cast<int>(best - (p + 5)), score, r});
  }
  return out;
}

// Class-wise non-maximum suppression.
std::vector<Candidate> suppress(const std::vector<Candidate>& all, float iou) {
  std::vector<Candidate> kept;
  std::vector<int> classes;
  for (const Candidate& c : all) classes.push_back(c.class_id);
  std::sort(classes.begin(), classes.end());
  classes.erase(std::unique(classes.begin(), classes.end()), classes.end());
  for (int cls : classes) {
    std::vector<cv::Rect2d> boxes;
    std::vector<float> scores;
    std::vector<const Candidate*> members;
    for (const Candidate& c : all) {
      if (c.class_id != cls) continue;
      boxes.push_back(c.box_input);
      scores.push_back(c.score);
      members.push_back(&c);
    }
    std::vector<int> keep;
    cv::dnn::NMSBoxes(boxes, scores, 0.0f, iou, keep);
    for (int k : keep) kept.push_back(*members[static_cast<std::size_t>(k)]);
  }
  return kept;
}

}  // namespace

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
  const std::string model = read_model_file(config.model_path);
  try {
    net_ = cv::dnn::readNetFromONNX(model.data(), model.size());
  } catch (const cv::Exception& e) {
    throw Error(ErrorCode::unsupported_format, config.model_path + ": OpenCV DNN cannot load this model: " + e.msg);
  }
  choose_compute(net_, config.compute);
}

std::vector<Instance> YoloSegSegmenter::segment(const cv::Mat& color_bgr) const {
  if (color_bgr.type() != CV_8UC3 || color_bgr.empty()) {
    throw Error(ErrorCode::invalid_argument, "YOLOv5-seg takes a non-empty 8-bit 3-channel colour image");
  }
  const int size = config_.input_size_px;
  const Letterbox l = letterbox(color_bgr, size);
  net_.setInput(cv::dnn::blobFromImage(l.image, 1.0 / 255.0, cv::Size(size, size), cv::Scalar(), true, false));
  std::vector<cv::Mat> out;
  try {
    net_.forward(out, std::vector<cv::String>{"output0", "output1"});
  } catch (const cv::Exception& e) {
    throw Error(ErrorCode::corrupt_payload, "YOLOv5-seg forward pass failed: " + e.msg);
  }
  const cv::Mat& det = out[0];
  const cv::Mat& proto = out[1];
  const int classes = static_cast<int>(config_.labels.size());
  if (det.dims != 3 || proto.dims != 4 || det.size[2] != 5 + classes + proto.size[1]) {
    throw Error(ErrorCode::corrupt_payload, "YOLOv5-seg outputs do not have the output0 / output1 layout for " +
                                                std::to_string(classes) + " classes");
  }
  const int k = proto.size[1], ph = proto.size[2], pw = proto.size[3];
  const cv::Mat rows(det.size[1], det.size[2], CV_32F, const_cast<float*>(det.ptr<float>()));
  const cv::Mat protos(k, ph * pw, CV_32F, const_cast<float*>(proto.ptr<float>()));
  const cv::Rect frame(cv::Point(0, 0), color_bgr.size());
  std::vector<Instance> instances;
  for (const Candidate& c : suppress(candidates(rows, classes, config_.score_threshold), config_.nms_iou)) {
    // Mask logits over the prototype grid, up to the input, back through the letterbox to the frame.
    cv::Mat logits = rows.row(c.row).colRange(5 + classes, 5 + classes + k) * protos;
    cv::Mat low = logits.reshape(1, ph), mask_input, mask_frame;
    cv::exp(-low, low);
    low = 1.0 / (1.0 + low);
    cv::resize(low, mask_input, cv::Size(size, size), 0, 0, cv::INTER_LINEAR);
    const cv::Rect content(cvRound(l.offset.x), cvRound(l.offset.y), cvRound(color_bgr.cols * l.scale),
                           cvRound(color_bgr.rows * l.scale));
    cv::resize(mask_input(content & cv::Rect(0, 0, size, size)), mask_frame, color_bgr.size(), 0, 0, cv::INTER_LINEAR);
    const cv::Rect2d b = c.box_input;
    const cv::Rect box =
        cv::Rect(cv::Point(cvRound((b.x - l.offset.x) / l.scale), cvRound((b.y - l.offset.y) / l.scale)),
                 cv::Point(cvRound((b.br().x - l.offset.x) / l.scale), cvRound((b.br().y - l.offset.y) / l.scale))) &
        frame;
    if (box.area() == 0) continue;
    Instance inst;
    inst.class_id = c.class_id;
    inst.class_name = config_.labels[static_cast<std::size_t>(c.class_id)];
    inst.score = c.score;
    inst.mask = cv::Mat::zeros(color_bgr.size(), CV_8UC1);
    inst.mask(box).setTo(255, mask_frame(box) > config_.mask_threshold);
    if (cv::countNonZero(inst.mask) == 0) continue;
    inst.box_px = cv::boundingRect(inst.mask);
    instances.push_back(std::move(inst));
  }
  std::sort(instances.begin(), instances.end(), [](const Instance& a, const Instance& b) { return a.score > b.score; });
  return instances;
}

}  // namespace swoop
