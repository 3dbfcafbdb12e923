#pragma once
// Where touching objects meet: concave creases in the depth, cut out of what may be labelled.

#include <opencv2/core.hpp>

#include "segmentation/geometric_segmenter_config.h"

namespace swoop {

// Objects standing side by side meet in a concave crease, a line up the image: there the depth lies behind the
// mean of the depths a few pixels to either side (a convex surface is nearer, a plane level with it). Such
// lines, tall and thin (not the blob of a mug's or bowl's inside, concave all over), and the one-pixel bridges of
// noise that remain on a removed support (a bin's floor), are taken out of what may be labelled, so touching
// objects come apart.
// depth_m: CV_32FC1 metres; off_support: CV_8UC1, cleared where a crease runs.
void cut_creases(const cv::Mat& depth_m, const GeometricSegmenterConfig& config, cv::Mat& off_support);

}  // namespace swoop
