#pragma once
// What the OpenCV DNN backends share: reading model files, choosing where the
// network runs, fitting a frame into the network's square input, and keeping
// the best of overlapping boxes.

#include <opencv2/dnn.hpp>
#include <string>
#include <vector>

namespace swoop {

// $SWOOP_MODEL_DIR if set, else the folder configured at build time (SWOOP_MODEL_DIR, by default
// ../shared/models beside the sources).
std::string default_model_dir();
// The whole file; throws swoop::Error(file_not_found / unreadable_file).
std::string read_model_file(const std::string& path);
// "cpu", "opencl" or "cuda"; throws swoop::Error(invalid_config) for one this OpenCV build lacks.
void choose_compute(cv::dnn::Net& net, const std::string& compute);
// An ONNX model set to run on `compute`; throws read_model_file's and choose_compute's errors, and
// unsupported_format for a file OpenCV cannot load.
cv::dnn::Net load_onnx(const std::string& path, const std::string& compute);

// Where the frame lands inside the square network input: scaled by `scale` (aspect kept), placed at `offset`,
// the rest filled with grey 114. YOLOv5 centres the frame; YOLOX puts it in the top-left corner.
enum class LetterboxPlacement { centre, top_left };
struct Letterbox {
  double scale = 1.0;
  cv::Point2d offset;
  cv::Rect content;  // the frame's pixels in the input
  cv::Mat image;     // the network input, CV_8UC3
  // A box in input pixels back in frame pixels, clipped to the frame.
  cv::Rect to_frame(const cv::Rect2d& input_box, const cv::Size& frame) const;
};
Letterbox letterbox(const cv::Mat& frame, int size_px, LetterboxPlacement placement);

// One row of a detector's output, before suppression.
struct ScoredBox {
  cv::Rect2d box;  // network-input pixels
  int class_id = -1;
  float score = 0.0f;
  int row = 0;
};
// Rows of [centre x, centre y, width, height, objectness, `classes` class scores, ...] (input pixels, scores
// already sigmoids): each row's best class, kept where objectness x class score >= threshold.
std::vector<ScoredBox> score_rows(const cv::Mat& rows, int classes, float threshold);
// Non-maximum suppression within each class; the kept boxes, highest score first.
std::vector<ScoredBox> suppress_per_class(const std::vector<ScoredBox>& boxes, float iou);

}  // namespace swoop
