#pragma once
// What the detector backends share: fitting a frame into the network's square
// input, and keeping the best of overlapping boxes.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "inference/model_file.h"
#include "inference/network.h"

namespace swoop {

// A network's input blob [1, 3, S, S] from a CV_8UC3 image: values scaled by `scale`, BGR swapped to RGB when
// asked.
Tensor image_tensor(const cv::Mat& image, double scale, bool swap_rb);
// A square image network's input size as its file declares it, or 0 when dynamic or the engine cannot tell.
int declared_input_size(const Network& network);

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
