#include "segmentation/segmenter.h"

#include <optional>

#include "core/error.h"

namespace swoop {

namespace {

class GeometricBackend : public Segmenter {
 public:
  explicit GeometricBackend(const GeometricSegmenterConfig& config) : config_(config) {}
  std::vector<Instance> segment(const cv::Mat&, const cv::Mat& depth, const CameraIntrinsics& k) override {
    if (!segmenter_ || !(intrinsics_ == k)) {  // its ray table belongs to one camera
      segmenter_.emplace(k, config_);
      intrinsics_ = k;
    }
    return segmenter_->segment(depth);
  }

 private:
  GeometricSegmenterConfig config_;
  CameraIntrinsics intrinsics_;
  std::optional<GeometricSegmenter> segmenter_;
};

class MaskRcnnBackend : public Segmenter {
 public:
  explicit MaskRcnnBackend(const MaskRcnnConfig& config) : segmenter_(config) {}
  std::vector<Instance> segment(const cv::Mat& color, const cv::Mat& depth, const CameraIntrinsics& k) override {
    if (color.empty()) throw Error(ErrorCode::invalid_argument, "the maskrcnn segmenter needs a colour image");
    std::vector<Instance> instances = segmenter_.segment(color);
    assign_median_depth(instances, depth, k.depth_scale_m_per_unit);
    return instances;
  }

 private:
  MaskRcnnSegmenter segmenter_;
};

}  // namespace

std::unique_ptr<Segmenter> make_segmenter(const SegmenterConfig& config) {
  if (config.kind == SegmenterKind::geometric) return std::make_unique<GeometricBackend>(config.geometric);
  if (config.maskrcnn.graph_path.empty()) {
    throw Error(ErrorCode::invalid_argument, "the maskrcnn segmenter needs its text graph (--maskrcnn-graph)");
  }
  return std::make_unique<MaskRcnnBackend>(config.maskrcnn);
}

}  // namespace swoop
