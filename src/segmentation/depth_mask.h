#pragma once
// A box is not a mask: a detection's pixel-exact mask from the depth inside its
// box. What the object stands on is removed (the frame's floor or table plane,
// found once per frame, and any raised surface wider than the object: a stand,
// not the object's own flat top), the box's pixels are split into
// depth-connected parts, and the parts the box frames are kept: the largest one
// and those within the object's own size of it in depth (a mug's inside and its
// wall, a handle), not the background behind it.

#include "core/config_table.h"
#include "segmentation/detection.h"
#include "segmentation/geometric_segmenter.h"

namespace swoop {

struct DepthMaskConfig {
  double box_margin = 0.1;           // of the box's width and height on each side: detector boxes clip edges
  double min_framed_fraction = 0.6;  // a part is framed by the box when this share of its pixels lies inside it
  int min_part_pixels = 20;          // smaller parts are depth noise
  int min_mask_pixels = 30;          // fewer: no mask
  // A mask that fills less of the box is not the detection's object: the detection is the support itself (a
  // "dining table") and what the mask found merely stands on it.
  double min_box_fill = 0.2;
};

// The "segmentation.fusion.depth_mask" section of the configuration.
const ConfigTable<DepthMaskConfig>& depth_mask_fields();

// The detection as an instance (class, score, box of the mask, median depth). When the box holds no object in
// depth, the mask is empty and mask_problem says why. `frame` comes from `geometry.analyse`. `within`, when
// given (CV_8UC1 at the frame's size): only its pixels may be the object's (a prompted model's mask of it).
Instance mask_from_depth(const Detection& detection, const FrameGeometry& frame, const GeometricSegmenter& geometry,
                         const DepthMaskConfig& config = {}, const cv::Mat& within = cv::Mat());

}  // namespace swoop
