#pragma once
// What a frame's depth says about an instance, whichever segmenter found it:
// how large it is in 3-D and how much of it lies on a surface things stand on.
// The facts target_rules.h judges: a "dining table" box whose mask is the table
// top, or a mask that spills onto the floor, are not objects to grasp.

#include <vector>

#include "geometry/ray_table.h"
#include "segmentation/geometric_segmenter.h"

namespace swoop {

// Largest robust extent (cluster_scoring.h's robust_extents along the points' principal axes) and support share of
// the valid depth under `mask`. Measured from at most max_points of its pixels, evenly strided.
ObjectMeasures measure_object(const cv::Mat& mask, const FrameGeometry& frame, const RayTable& rays,
                              int max_points = 4000);
// Each instance's measures, in place.
void measure_objects(std::vector<Instance>& instances, const FrameGeometry& frame, const RayTable& rays);

}  // namespace swoop
