#pragma once
// This frame's depth clusters told apart and named by the instances of an
// earlier frame (a slow segmenter's, on its own thread): a cluster one earlier
// instance overlaps takes its class; a cluster several overlap (touching objects
// that depth joins) is split between them along their masks. The depth of this
// frame draws every mask; the earlier masks, off by the motion since, only say
// which pixels belong together.

#include <vector>

#include "segmentation/geometric_segmenter.h"

namespace swoop {

// clusters: this frame's (geometry.segment). earlier: the slow segmenter's instances of an earlier frame. An
// earlier instance overlaps a cluster when at least `min_share` of the cluster or of itself lies on the other.
std::vector<Instance> label_from_earlier(const std::vector<Instance>& clusters, const std::vector<Instance>& earlier,
                                         const FrameGeometry& frame, const GeometricSegmenter& geometry,
                                         double min_share = 0.2);

}  // namespace swoop
