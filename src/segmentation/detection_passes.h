#pragma once
// A small object far away is a few pixels in a frame that the detector sees at
// two thirds of its size (640 px into 416). More passes over smaller crops give it
// more pixels: tiles over the whole frame when nothing is tracked (each crop of
// tile_px scaled up to the network's input), and once a target is tracked a zoom,
// one crop around it at the camera's full resolution, so that the object fills
// the network's input as the drone closes in from afar. The passes' detections
// are merged: per class, the best of overlapping boxes.

#include <optional>
#include <vector>

#include "segmentation/detection_passes_config.h"
#include "segmentation/yolox_detector.h"

namespace swoop {

// Overlapping tiles of tile_px covering the frame (the last of a row or column flush with the border); none when
// the frame is no larger than a tile.
std::vector<cv::Rect> tile_grid(const cv::Size& frame, int tile_px, double overlap);
// The square crop of the zoom around a target's box, inside the frame.
cv::Rect zoom_crop(const cv::Rect& target, const cv::Size& frame, const DetectionPassesConfig& config);

// The detector on one crop, its boxes in frame pixels; a box cut by an edge of the crop that is not the frame's
// is dropped (its object lies partly outside: another pass sees it whole).
std::vector<Detection> detect_in(const YoloxDetector& detector, const cv::Mat& color_bgr, const cv::Rect& crop);
// Per class, the best of boxes that overlap by more than `iou` or of which one holds most of the other.
std::vector<Detection> merge_passes(std::vector<Detection> detections, float iou);

// The whole frame, then the zoom on `tracked` (the target's box on the frame before) or, without one, the tiles.
std::vector<Detection> detect_in_passes(const YoloxDetector& detector, const cv::Mat& color_bgr,
                                        const std::optional<cv::Rect>& tracked, const DetectionPassesConfig& config);

}  // namespace swoop
