#pragma once
// Touching objects that depth joins often differ sharply in colour (a drill, a
// can and a bottle on a table). Without a prompted mask model, a cluster is cut
// along its strong colour edges, but only where the surfaces either side of the
// cut meet at a step or fold into a valley, as touching objects do: a printed
// label or picture lies on its object's own surface, a lid's top meets its side
// at a ridge, and both stay with their object.

#include <vector>

#include "core/config_table.h"
#include "segmentation/geometric_segmenter.h"

namespace swoop {

struct ColourSplitConfig {
  bool enabled = true;
  double edge_threshold = 100.0;    // Canny's upper threshold on the colour image blurred by 1.5 px (lower: half)
  double min_part_share = 0.15;     // of the cluster: smaller colour regions are texture, not objects
  int seam_px = 5;                  // the band either side of a cut whose surfaces are compared
  double min_seam_step_m = 0.006;   // either side's points this far off the other side's plane: a step
  double sigma_per_z2 = 0.0022;     // depth noise at z (sigma_z = this z^2): a step must exceed 1.5 sigma too
  double min_seam_fold_rad = 0.44;  // or fold away from the camera by more (25 degrees: a valley between two
                                    // objects; an object's own edges are ridges)
};

// The "segmentation.colour_split" section of the configuration.
const ConfigTable<ColourSplitConfig>& colour_split_fields();

// The parts of `cluster` (CV_8UC1, 255 on it) cut so; the cluster itself, alone, when no cut holds.
std::vector<cv::Mat> colour_parts(const cv::Mat& cluster, const cv::Mat& color_bgr, const FrameGeometry& frame,
                                  const RayTable& rays, const ColourSplitConfig& config);

// The clusters with those cut apart; each part keeps its cluster's score and is named by its own size.
std::vector<Instance> split_by_colour(const std::vector<Instance>& clusters, const cv::Mat& color_bgr,
                                      const FrameGeometry& frame, const GeometricSegmenter& geometry,
                                      const ColourSplitConfig& config);

}  // namespace swoop
