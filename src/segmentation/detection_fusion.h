#pragma once
// Detections (class, box) and the geometric segmenter's clusters (pixel-exact,
// class-agnostic) of one frame, made one list of instances: each cluster
// labelled by the detection it holds, a cluster holding several detections
// (touching objects) split between them (unless they are one object under two classes), a detection without a cluster
// masked from the depth in its box, and the clusters no detection explains kept with their size labels.

#include <vector>

#include "core/config_table.h"
#include "segmentation/depth_mask.h"
#include "segmentation/detection.h"
#include "segmentation/geometric_segmenter.h"

namespace swoop {

// Where the boxes were seen.
enum class DetectionSource {
  this_frame,     // on this very frame: each detection's mask from the depth in its box, exact to the pixel
  earlier_frame,  // on an earlier one (detect-then-track): boxes are approximate, masks come from the clusters
};

struct FusionConfig {
  double min_box_share = 0.3;  // a cluster holds a detection when this share of its box's pixels are the cluster's
  // An earlier frame's detection labels the cluster it holds when the cluster's box is at most this many times
  // the detection's box; a larger cluster is the object joined to what it touches: masked from depth, cut at the box.
  double max_cluster_to_box_area = 2.0;
  // Two detections in one cluster whose boxes overlap more than this are one object under two classes (NMS is per
  // class): they share its mask instead of splitting it.
  double same_object_box_iou = 0.5;
  DepthMaskConfig depth_mask;
};

// The "segmentation.fusion" section of the configuration.
const ConfigTable<FusionConfig>& fusion_fields();

// clusters: geometry.segment(frame). Detection instances first (highest score first), then the unexplained
// clusters.
std::vector<Instance> fuse_detections(const std::vector<Detection>& detections, const std::vector<Instance>& clusters,
                                      const FrameGeometry& frame, const GeometricSegmenter& geometry,
                                      DetectionSource source, const FusionConfig& config = {});

}  // namespace swoop
