#pragma once
// One interface over the segmentation backends, so that a server picks one by
// name from its configuration: the weight-free geometric segmenter (depth),
// Mask R-CNN or YOLOv5-seg (colour; instance depths filled in from the depth
// image), and YOLOX (colour detections, each given a mask from the depth inside its box).

#include <memory>

#include "core/config_table.h"
#include "core/enum_names.h"
#include "segmentation/colour_split.h"
#include "segmentation/detection_fusion.h"
#include "segmentation/geometric_segmenter.h"
#include "segmentation/mask_rcnn_segmenter.h"
#include "segmentation/prompted_fusion.h"
#include "segmentation/yolo_seg_segmenter.h"
#include "segmentation/yolox_detector.h"

namespace swoop {

enum class SegmenterKind { geometric, maskrcnn, yoloseg, yolox };
inline constexpr EnumNames<SegmenterKind, 4> kSegmenterNames{{{{SegmenterKind::geometric, "geometric"},
                                                               {SegmenterKind::maskrcnn, "maskrcnn"},
                                                               {SegmenterKind::yoloseg, "yoloseg"},
                                                               {SegmenterKind::yolox, "yolox"}}},
                                                             "segmenter"};

// Where the geometric and yolox segmenters' masks come from.
enum class InstanceMasks {
  automatic,  // prompted in `swoop plan` where the model runs, depth elsewhere (a stream cannot wait for the encoder)
  depth,      // depth alone: detections' boxes and the geometric clusters
  prompted,   // a prompted mask model (miniSAM), cleaned with depth (prompted_fusion.h)
};
inline constexpr EnumNames<InstanceMasks, 3> kInstanceMasksNames{
    {{{InstanceMasks::automatic, "auto"}, {InstanceMasks::depth, "depth"}, {InstanceMasks::prompted, "prompted"}}},
    "instance masks"};

struct SegmenterConfig {
  SegmenterKind kind = SegmenterKind::geometric;
  InstanceMasks masks = InstanceMasks::automatic;
  PromptedFusionConfig prompted;   // masks prompted
  ColourSplitConfig colour_split;  // masks depth, with colour
  GeometricSegmenterConfig geometric;
  MaskRcnnConfig maskrcnn;  // graph_path (and weights_path) required for maskrcnn
  YoloSegConfig yoloseg;    // model_path required for yoloseg
  YoloxConfig yolox;        // model_path defaults to yolox_nano/yolox_nano.onnx in default_model_dir()
  FusionConfig fusion;      // yolox: detections with the clusters; support planes and continuity as `geometric`
  // yolox: the detector on its own thread, each frame labelled from the newest detection (see detect_then_track.h)
  bool detect_then_track = false;
  double max_detection_age_s = 0.5;
};

// The "segmentation" section of the configuration.
const ConfigTable<SegmenterConfig>& segmenter_fields();

// Which detection labelled the last frame, for backends that detect on other frames than they segment.
struct DetectionUse {
  double detect_ms = -1.0;  // the detector's own time on its frame; -1: no detection used
  double age_ms = -1.0;     // from that frame to this one
  std::string note;         // why none was used ("no detection yet", "newest detection 812 ms old"); else empty
};

class Segmenter {
 public:
  virtual ~Segmenter() = default;
  // Frames may change camera between calls (the native stream carries intrinsics per frame).
  // Throws swoop::Error for images the backend cannot take. Not thread-safe.
  virtual std::vector<Instance> segment(const cv::Mat& color_bgr, const cv::Mat& depth,
                                        const CameraIntrinsics& intrinsics) = 0;
  // After segment(); a backend that detects on the frame it segments says detect_ms of that frame, age 0.
  virtual DetectionUse detection_use() const { return {}; }
  // The target chosen on the frame just segmented, or none: a detecting backend zooms on it in the next frames
  // (detection_passes.h).
  virtual void track(const std::optional<cv::Rect>& target_box_px) { (void)target_box_px; }
  // What runs its network and where, for a person: "yolox: onnxruntime 1.30.0 on cpu", with the reason when that
  // is not where it was asked to run; empty for a backend without a network.
  virtual std::string engine_summary() const { return {}; }
};

// "yolox: onnxruntime 1.30.0 on cpu" and, after "; ", the network's note when it has one.
std::string engine_summary(const std::string& backend, const Network& network);

// Throws swoop::Error (invalid_argument: maskrcnn without a graph; invalid_config: detect-then-track for another
// backend than yolox, or a non-positive detection age, prompted masks for a backend with masks of its own or
// with detect-then-track; the backend's own load errors, the prompted model's). Masks `auto` are depth here.
std::unique_ptr<Segmenter> make_segmenter(const SegmenterConfig& config);

// For one frame: `auto` masks made prompted where the model runs, else depth (`why` says which and, when depth,
// why), and prompted masks inline.
SegmenterConfig with_masks_for_one_frame(SegmenterConfig config, std::string& why);

}  // namespace swoop
