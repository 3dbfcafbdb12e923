#pragma once
// One interface over the segmentation backends, so that a server picks one by
// name from its configuration: the weight-free geometric segmenter (depth),
// Mask R-CNN or YOLOv5-seg (colour; instance depths filled in from the depth
// image), and YOLOX (colour detections, each given a mask from the depth inside its box).

#include <memory>

#include "core/enum_names.h"
#include "segmentation/geometric_segmenter.h"
#include "segmentation/mask_rcnn_segmenter.h"
#include "segmentation/detection_fusion.h"
#include "segmentation/yolo_seg_segmenter.h"
#include "segmentation/yolox_detector.h"

namespace swoop {

enum class SegmenterKind { geometric, maskrcnn, yoloseg, yolox };
inline constexpr EnumNames<SegmenterKind, 4> kSegmenterNames{{{{SegmenterKind::geometric, "geometric"},
                                                               {SegmenterKind::maskrcnn, "maskrcnn"},
                                                               {SegmenterKind::yoloseg, "yoloseg"},
                                                               {SegmenterKind::yolox, "yolox"}}},
                                                             "segmenter"};

struct SegmenterConfig {
  SegmenterKind kind = SegmenterKind::geometric;
  GeometricSegmenterConfig geometric;
  MaskRcnnConfig maskrcnn;  // graph_path (and weights_path) required for maskrcnn
  YoloSegConfig yoloseg;    // model_path required for yoloseg
  YoloxConfig yolox;        // model_path defaults to yolox_nano/yolox_nano.onnx in default_model_dir()
  FusionConfig fusion;      // yolox: detections with the clusters; support planes and continuity as `geometric`
};

class Segmenter {
 public:
  virtual ~Segmenter() = default;
  // Frames may change camera between calls (the native stream carries intrinsics per frame).
  // Throws swoop::Error for images the backend cannot take. Not thread-safe.
  virtual std::vector<Instance> segment(const cv::Mat& color_bgr, const cv::Mat& depth,
                                        const CameraIntrinsics& intrinsics) = 0;
};

// Throws swoop::Error (invalid_argument: maskrcnn without a graph; the backend's own load errors).
std::unique_ptr<Segmenter> make_segmenter(const SegmenterConfig& config);

}  // namespace swoop
