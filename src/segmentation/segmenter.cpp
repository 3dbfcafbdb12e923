#include "segmentation/segmenter.h"

#include <optional>

#include "core/error.h"
#include "core/stopwatch.h"
#include "segmentation/detect_then_track.h"
#include "segmentation/detection_passes.h"
#include "segmentation/object_measures.h"
#include "segmentation/prompted_track.h"

namespace swoop {

std::string engine_summary(const std::string& backend, const Network& network) {
  const std::string note = network.note();
  return backend + ": " + network.engine_version() + " on " + network.compute() + (note.empty() ? "" : "; " + note);
}

namespace {

void require_colour(const cv::Mat& color, const cv::Mat& depth, const char* name) {
  if (color.empty())
    throw Error(ErrorCode::invalid_argument, std::string("the ") + name + " segmenter needs a colour image");
  if (color.size() != depth.size()) {
    throw Error(ErrorCode::size_mismatch, std::string("the ") + name + " segmenter's colour image is " +
                                              std::to_string(color.cols) + "x" + std::to_string(color.rows) +
                                              " but the depth is " + std::to_string(depth.cols) + "x" +
                                              std::to_string(depth.rows));
  }
}

// The geometric clusters, labelled by a detector's boxes (yolox) and masked by a prompted model where configured;
// the support found once per frame.
class ClusterBackend : public Segmenter {
 public:
  explicit ClusterBackend(const SegmenterConfig& c)
      : geometry_(c.geometric), fusion_(c.fusion), prompted_(c.prompted), colour_split_(c.colour_split) {
    if (c.kind == SegmenterKind::yolox) detector_.emplace(c.yolox);
    if (c.masks == InstanceMasks::prompted) model_.emplace(c.prompted.model);
  }
  std::vector<Instance> segment(const cv::Mat& color, const cv::Mat& depth, const CameraIntrinsics& k) override {
    if (detector_ || model_) require_colour(color, depth, detector_ ? "yolox" : "prompted masks'");
    const GeometricSegmenter& geometry = geometry_(k);
    const FrameGeometry frame = geometry.analyse(depth);
    std::vector<Detection> detections;
    if (detector_) {
      const Stopwatch time;
      detections = detect_in_passes(*detector_, color, tracked_, detector_->config().passes);
      use_ = {time.elapsed_ms(), 0.0, ""};
    }
    std::vector<Instance> clusters = geometry.segment(frame);
    if (model_) {
      return fuse_prompted(detections, clusters, frame, geometry, *model_, model_->embed(color), prompted_, fusion_);
    }
    if (!color.empty()) clusters = split_by_colour(clusters, color, frame, geometry, colour_split_);
    if (!detector_) return clusters;
    return fuse_detections(detections, clusters, frame, geometry, DetectionSource::this_frame, fusion_);
  }
  DetectionUse detection_use() const override { return use_; }
  void track(const std::optional<cv::Rect>& target_box_px) override { tracked_ = target_box_px; }
  std::string engine_summary() const override {
    std::string summary = detector_ ? swoop::engine_summary("yolox", detector_->network()) : "";
    if (model_) summary += (summary.empty() ? "" : "; ") + swoop::engine_summary("prompted masks", model_->encoder());
    return summary;
  }

 private:
  GeometryForCamera geometry_;
  FusionConfig fusion_;
  PromptedFusionConfig prompted_;
  ColourSplitConfig colour_split_;
  std::optional<YoloxDetector> detector_;
  std::optional<PromptedMaskModel> model_;
  DetectionUse use_;
  std::optional<cv::Rect> tracked_;
};

// A colour-only network; the instances' depths and measures come from the depth image.
template <class Model, class Config>
class ColourBackend : public Segmenter {
 public:
  ColourBackend(const Config& config, const GeometricSegmenterConfig& geometric, const char* name)
      : segmenter_(config), geometry_(geometric), name_(name) {}
  std::vector<Instance> segment(const cv::Mat& color, const cv::Mat& depth, const CameraIntrinsics& k) override {
    require_colour(color, depth, name_);
    const GeometricSegmenter& geometry = geometry_(k);
    const FrameGeometry frame = geometry.analyse(depth);
    std::vector<Instance> instances = segmenter_.segment(color);
    assign_median_depth(instances, depth, k.depth_scale_m_per_unit);
    measure_objects(instances, frame, geometry.rays());
    return instances;
  }
  std::string engine_summary() const override {
    if constexpr (requires { segmenter_.network(); }) {
      return swoop::engine_summary(name_, segmenter_.network());
    } else {
      return std::string(name_) + ": opencv " + CV_VERSION + " on " + segmenter_.config().compute;
    }
  }

 private:
  Model segmenter_;
  GeometryForCamera geometry_;
  const char* name_;
};

}  // namespace

std::unique_ptr<Segmenter> make_segmenter(const SegmenterConfig& config) {
  if (config.detect_then_track) {
    if (config.masks == InstanceMasks::prompted) {
      throw Error(ErrorCode::invalid_config,
                  "prompted masks with detect-then-track are not built yet: masks depth, or no detect-then-track");
    }
    if (config.kind != SegmenterKind::yolox) {
      throw Error(ErrorCode::invalid_config,
                  "detect-then-track runs the yolox detector, not " + kSegmenterNames.name(config.kind));
    }
    if (!(config.max_detection_age_s > 0.0)) {
      throw Error(ErrorCode::invalid_config, "detect-then-track needs a positive max_detection_age_s");
    }
    return std::make_unique<DetectThenTrack>(config.yolox, config.geometric, config.fusion, config.colour_split,
                                             config.max_detection_age_s);
  }
  if (config.kind == SegmenterKind::geometric || config.kind == SegmenterKind::yolox) {
    if (config.masks == InstanceMasks::prompted && config.prompted.own_thread) {
      SegmenterConfig inline_config = config;
      inline_config.prompted.own_thread = false;
      return std::make_unique<PromptedTrack>(std::make_unique<ClusterBackend>(inline_config), config,
                                             config.prompted.max_age_s);
    }
    return std::make_unique<ClusterBackend>(config);
  }
  if (config.masks == InstanceMasks::prompted) {
    throw Error(ErrorCode::invalid_config, "prompted masks are for the geometric and yolox segmenters; " +
                                               kSegmenterNames.name(config.kind) + " makes masks of its own");
  }
  if (config.kind == SegmenterKind::yoloseg) {
    if (config.yoloseg.model_path.empty()) {
      throw Error(ErrorCode::invalid_argument, "the yoloseg segmenter needs its ONNX model (--yoloseg-model)");
    }
    return std::make_unique<ColourBackend<YoloSegSegmenter, YoloSegConfig>>(config.yoloseg, config.geometric,
                                                                            "yoloseg");
  }
  if (config.maskrcnn.graph_path.empty()) {
    throw Error(ErrorCode::invalid_argument, "the maskrcnn segmenter needs its text graph (--maskrcnn-graph)");
  }
  return std::make_unique<ColourBackend<MaskRcnnSegmenter, MaskRcnnConfig>>(config.maskrcnn, config.geometric,
                                                                            "maskrcnn");
}

SegmenterConfig with_masks_for_one_frame(SegmenterConfig config, std::string& why) {
  config.prompted.own_thread = false;  // no later frame to name
  if (config.masks != InstanceMasks::automatic) return config;
  std::string why_not;
  const bool colour_backend = config.kind == SegmenterKind::maskrcnn || config.kind == SegmenterKind::yoloseg;
  if (!colour_backend && prompted_masks_available(config.prompted.model, why_not)) {
    config.masks = InstanceMasks::prompted;
    why = "masks prompted (the model runs here)";
  } else {
    config.masks = InstanceMasks::depth;
    why = colour_backend ? "masks the network's own" : "masks from depth: " + why_not;
  }
  return config;
}

namespace {

// Where every network runs: the backends' own settings, set together (Mask R-CNN's graph is OpenCV's alone).
void read_compute(SegmenterConfig& c, const nlohmann::json& j) {
  const std::string compute = ConfigValue<std::string>::read(j);
  if (compute != "cpu" && compute != "opencl" && compute != "cuda") {
    throw std::invalid_argument("must be cpu, opencl or cuda");
  }
  c.yolox.network.compute = c.maskrcnn.compute = c.yoloseg.network.compute = c.prompted.model.network.compute = compute;
}
void read_engine(SegmenterConfig& c, const nlohmann::json& j) {
  c.yolox.network.engine = c.yoloseg.network.engine = c.prompted.model.network.engine =
      kEngineNames.parse(ConfigValue<std::string>::read(j));
}
void read_library(SegmenterConfig& c, const nlohmann::json& j) {
  c.yolox.network.onnxruntime_library = c.yoloseg.network.onnxruntime_library =
      c.prompted.model.network.onnxruntime_library = ConfigValue<std::string>::read(j);
}

}  // namespace

const ConfigTable<SegmenterConfig>& segmenter_fields() {
  static const ConfigTable<SegmenterConfig> table = [] {
    ConfigTable<SegmenterConfig> t;
    t.choice("segmenter", kSegmenterNames, "which segmenter finds the instances", &SegmenterConfig::kind)
        .choice("masks", kInstanceMasksNames,
                "geometric and yolox: masks from depth, or from a prompted model cleaned with depth (auto: prompted "
                "in swoop plan where the model runs, depth in a stream)",
                &SegmenterConfig::masks)
        .custom(
            "engine", "",
            "what runs the ONNX networks: auto (ONNX Runtime where it loads, else OpenCV DNN), " + kEngineNames.list(),
            [](const SegmenterConfig& c) { return nlohmann::json(kEngineNames.name(c.yolox.network.engine)); },
            read_engine)
        .custom(
            "compute", "", "where the networks run: cpu, cuda (either engine, as its build has it) or opencl (OpenCV)",
            [](const SegmenterConfig& c) { return nlohmann::json(c.yolox.network.compute); }, read_compute)
        .custom(
            "onnxruntime_library", "",
            "ONNX Runtime's libonnxruntime.so.1 (empty: $SWOOP_ONNXRUNTIME_LIBRARY, else the one scripts/setup.sh "
            "installed); an official GPU build here runs compute cuda",
            [](const SegmenterConfig& c) { return nlohmann::json(c.yolox.network.onnxruntime_library); }, read_library)
        .value("detect_then_track", "", "yolox: the detector on its own thread, each frame labelled from the newest",
               &SegmenterConfig::detect_then_track)
        .value("max_detection_age_s", "s", "detect-then-track: older detections label nothing",
               &SegmenterConfig::max_detection_age_s, Bound::positive)
        .section("geometric", geometric_segmenter_fields(), "the weight-free segmenter (and yolox's clusters)",
                 &SegmenterConfig::geometric)
        .section("fusion", fusion_fields(), "yolox: its detections joined with the clusters", &SegmenterConfig::fusion)
        .section("prompted", prompted_fusion_fields(), "masks prompted: the model and its prompts",
                 &SegmenterConfig::prompted)
        .section("colour_split", colour_split_fields(), "masks depth: clusters cut where colour and surface change",
                 &SegmenterConfig::colour_split)
        .section("yolox", yolox_fields(), "the YOLOX detector", &SegmenterConfig::yolox)
        .section("maskrcnn", mask_rcnn_fields(), "the TF Mask R-CNN, through OpenCV", &SegmenterConfig::maskrcnn)
        .section("yoloseg", yolo_seg_fields(), "a YOLOv5-seg ONNX export", &SegmenterConfig::yoloseg);
    return t;
  }();
  return table;
}

}  // namespace swoop
