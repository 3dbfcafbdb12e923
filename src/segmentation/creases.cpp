#include "segmentation/creases.h"

#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/label_sets.h"

namespace swoop {

namespace {

// The 8-connected components of the crease pixels, labelled as the pixels are found row by row (they are few,
// so nothing scans the whole image again); each component's bounding box tells a line from a blob.
class CreaseComponents {
 public:
  explicit CreaseComponents(int width) : above_(static_cast<std::size_t>(width) + 2, -1), here_(above_) {}

  void start_row(int v) {
    for (std::size_t i = row_above_; i < row_here_; ++i) above_[pixels_[i].column()] = -1;
    std::swap(above_, here_);
    row_above_ = row_here_, row_here_ = pixels_.size(), v_ = v;
  }
  // Pixels of a row from left to right.
  void add(int u) {
    const auto c = static_cast<std::size_t>(u) + 1;  // columns shifted by one: u - 1 exists at the border
    std::int32_t label = -1;
    for (const std::int32_t n : {here_[c - 1], above_[c - 1], above_[c], above_[c + 1]}) {
      if (n < 0) continue;
      if (label < 0) {
        label = n;
      } else {
        sets_.join(label, n);
      }
    }
    if (label < 0) label = sets_.add();
    here_[c] = label;
    pixels_.push_back({u, v_, label});
  }
  // Clears in `free` the pixels of components at least min_length_px tall and three times taller than wide.
  void cut_lines(cv::Mat& free, int min_length_px) {
    std::vector<cv::Rect> box(sets_.size());
    for (const Pixel& p : pixels_) box[static_cast<std::size_t>(sets_.find(p.label))] |= cv::Rect(p.u, p.v, 1, 1);
    for (const Pixel& p : pixels_) {
      const cv::Rect& b = box[static_cast<std::size_t>(sets_.find(p.label))];
      if (b.height >= min_length_px && b.height >= 3 * b.width) free.at<std::uint8_t>(p.v, p.u) = 0;
    }
  }

 private:
  struct Pixel {
    int u, v;
    std::int32_t label;
    std::size_t column() const { return static_cast<std::size_t>(u) + 1; }
  };
  std::vector<std::int32_t> above_, here_;  // labels of the row above and of this one, -1 where no crease
  std::vector<Pixel> pixels_;
  std::size_t row_above_ = 0, row_here_ = 0;  // where each row's pixels begin
  int v_ = 0;
  LabelSets sets_;
};

}  // namespace

void cut_creases(const cv::Mat& z, const GeometricSegmenterConfig& config, cv::Mat& free) {
  const int s = config.crease_step_px;
  CreaseComponents creases(z.cols);
  for (int v = 0; v < z.rows; ++v) {
    const float* row = z.ptr<float>(v);
    const auto* ok = free.ptr<std::uint8_t>(v);
    creases.start_row(v);
    for (int u = s; u < z.cols - s; ++u) {
      if (!ok[u] || !ok[u - s] || !ok[u + s]) continue;
      const float limit = std::max(config.crease_min_depth_m, config.crease_per_z2 * row[u] * row[u]);
      if (row[u] - 0.5f * (row[u - s] + row[u + s]) > limit) creases.add(u);
    }
  }
  creases.cut_lines(free, config.crease_min_length_px);
  cv::morphologyEx(free, free, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_CROSS, cv::Size(3, 3)));
}

}  // namespace swoop
