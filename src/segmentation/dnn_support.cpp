#include "segmentation/dnn_support.h"

#include <algorithm>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

namespace swoop {

Tensor image_tensor(const cv::Mat& image, double scale, bool swap_rb) {
  return Tensor::of_blob(cv::dnn::blobFromImage(image, scale, image.size(), cv::Scalar(), swap_rb, false));
}

int declared_input_size(const Network& network) {
  const std::vector<std::int64_t> shape = network.input_shape("");
  if (shape.size() != 4 || shape[2] <= 0 || shape[2] != shape[3]) return 0;
  return static_cast<int>(shape[2]);
}

cv::Rect Letterbox::to_frame(const cv::Rect2d& b, const cv::Size& frame) const {
  const cv::Point tl(cvRound((b.x - offset.x) / scale), cvRound((b.y - offset.y) / scale));
  const cv::Point br(cvRound((b.br().x - offset.x) / scale), cvRound((b.br().y - offset.y) / scale));
  return cv::Rect(tl, br) & cv::Rect(cv::Point(0, 0), frame);
}

Letterbox letterbox(const cv::Mat& frame, int size, LetterboxPlacement placement) {
  Letterbox l;
  l.scale = std::min(static_cast<double>(size) / frame.cols, static_cast<double>(size) / frame.rows);
  // YOLOX truncates the scaled size (int(w * r)); YOLOv5 rounds it.
  const bool corner = placement == LetterboxPlacement::top_left;
  const cv::Size scaled = corner
                              ? cv::Size(static_cast<int>(frame.cols * l.scale), static_cast<int>(frame.rows * l.scale))
                              : cv::Size(cvRound(frame.cols * l.scale), cvRound(frame.rows * l.scale));
  if (!corner) l.offset = {(size - scaled.width) / 2.0, (size - scaled.height) / 2.0};
  l.content = cv::Rect(cvRound(l.offset.x), cvRound(l.offset.y), scaled.width, scaled.height);
  l.image = cv::Mat(size, size, CV_8UC3, cv::Scalar(114, 114, 114));
  cv::Mat resized;
  cv::resize(frame, resized, scaled, 0, 0, cv::INTER_LINEAR);
  resized.copyTo(l.image(l.content));
  return l;
}

std::vector<ScoredBox> score_rows(const cv::Mat& rows, int classes, float threshold) {
  std::vector<ScoredBox> out;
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

std::vector<ScoredBox> suppress_per_class(const std::vector<ScoredBox>& all, float iou) {
  std::vector<int> classes;
  for (const ScoredBox& c : all) classes.push_back(c.class_id);
  std::sort(classes.begin(), classes.end());
  classes.erase(std::unique(classes.begin(), classes.end()), classes.end());
  std::vector<ScoredBox> kept;
  for (int cls : classes) {
    std::vector<cv::Rect2d> boxes;
    std::vector<float> scores;
    std::vector<const ScoredBox*> members;
    for (const ScoredBox& c : all) {
      if (c.class_id != cls) continue;
      boxes.push_back(c.box);
      scores.push_back(c.score);
      members.push_back(&c);
    }
    std::vector<int> keep;
    cv::dnn::NMSBoxes(boxes, scores, 0.0f, iou, keep);
    for (int k : keep) kept.push_back(*members[static_cast<std::size_t>(k)]);
  }
  std::stable_sort(kept.begin(), kept.end(), [](const ScoredBox& a, const ScoredBox& b) { return a.score > b.score; });
  return kept;
}

}  // namespace swoop
