#pragma once
// One interface over the segmentation backends, so that a server picks one by
// name from its configuration: the weight-free geometric segmenter (depth),
// Mask R-CNN or YOLOv5-seg (colour; instance depths filled in from the depth
// image).

#include <memory>

#include "core/enum_names.h"
#include "segmentation/geometric_segmenter.h"
#include "segmentation/mask_rcnn_segmenter.h"
#include "segmentation/yolo_seg_segmenter.h"

namespace swoop {

enum class SegmenterKind { geometric, maskrcnn, yoloseg };
inline constexpr EnumNames<SegmenterKind, 3> kSegmenterNames{{{{SegmenterKind::geometric, "geometric"},
                                                               {SegmenterKind::maskrcnn, "maskrcnn"},
                                                               {SegmenterKind::yoloseg, "yoloseg"}}},
                                                             "segmenter"};

struct SegmenterConfig {
  SegmenterKind kind = SegmenterKind::geometric;
  GeometricSegmenterConfig geometric;
  MaskRcnnConfig maskrcnn;  // graph_path (and weights_path) required for maskrcnn
  YoloSegConfig yoloseg;    // model_path required for yoloseg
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
