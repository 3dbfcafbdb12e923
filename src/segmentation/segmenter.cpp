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

// A colour-only network; the instances' depths come from the depth image.
template <class Network, class Config>
class ColourBackend : public Segmenter {
 public:
  ColourBackend(const Config& config, const char* name) : segmenter_(config), name_(name) {}
  std::vector<Instance> segment(const cv::Mat& color, const cv::Mat& depth, const CameraIntrinsics& k) override {
    if (color.empty())
      throw Error(ErrorCode::invalid_argument, std::string("the ") + name_ + " segmenter needs a colour image");
    std::vector<Instance> instances = segmenter_.segment(color);
    assign_median_depth(instances, depth, k.depth_scale_m_per_unit);
    return instances;
  }

 private:
  Network segmenter_;
  const char* name_;
};

}  // namespace

std::unique_ptr<Segmenter> make_segmenter(const SegmenterConfig& config) {
  if (config.kind == SegmenterKind::geometric) return std::make_unique<GeometricBackend>(config.geometric);
  if (config.kind == SegmenterKind::yoloseg) {
    if (config.yoloseg.model_path.empty()) {
      throw Error(ErrorCode::invalid_argument, "the yoloseg segmenter needs its ONNX model (--yoloseg-model)");
    }
    return std::make_unique<ColourBackend<YoloSegSegmenter, YoloSegConfig>>(config.yoloseg, "yoloseg");
  }
  if (config.maskrcnn.graph_path.empty()) {
    throw Error(ErrorCode::invalid_argument, "the maskrcnn segmenter needs its text graph (--maskrcnn-graph)");
  }
  return std::make_unique<ColourBackend<MaskRcnnSegmenter, MaskRcnnConfig>>(config.maskrcnn, "maskrcnn");
}

}  // namespace swoop
