#include "segmentation/detection_passes.h"

#include <algorithm>
#include <cmath>

namespace swoop {

namespace {

// Starts of `count` tiles of `tile` over `length`, the last flush with the end.
std::vector<int> starts(int length, int tile, double overlap) {
  if (length <= tile) return {0};
  const int stride = std::max(1, static_cast<int>(std::lround(tile * (1.0 - overlap))));
  std::vector<int> out;
  for (int s = 0; s + tile < length; s += stride) out.push_back(s);
  out.push_back(length - tile);
  return out;
}

double overlap_of_smaller(const cv::Rect& a, const cv::Rect& b) {
  return static_cast<double>((a & b).area()) / std::max(1, std::min(a.area(), b.area()));
}

double iou(const cv::Rect& a, const cv::Rect& b) {
  const double inter = (a & b).area();
  return inter / std::max(1.0, a.area() + b.area() - inter);
}

}  // namespace

std::vector<cv::Rect> tile_grid(const cv::Size& frame, int tile_px, double overlap) {
  if (frame.width <= tile_px && frame.height <= tile_px) return {};
  std::vector<cv::Rect> tiles;
  for (int y : starts(frame.height, tile_px, overlap)) {
    for (int x : starts(frame.width, tile_px, overlap)) {
      tiles.push_back(cv::Rect(x, y, tile_px, tile_px) & cv::Rect({0, 0}, frame));
    }
  }
  return tiles;
}

cv::Rect zoom_crop(const cv::Rect& target, const cv::Size& frame, const DetectionPassesConfig& config) {
  const int side =
      std::min(std::min(frame.width, frame.height),
               std::max(config.min_zoom_crop_px,
                        static_cast<int>(std::lround(config.zoom_context * std::max(target.width, target.height)))));
  const cv::Point centre(target.x + target.width / 2, target.y + target.height / 2);
  const int x = std::clamp(centre.x - side / 2, 0, frame.width - side);
  const int y = std::clamp(centre.y - side / 2, 0, frame.height - side);
  return {x, y, side, side};
}

std::vector<Detection> detect_in(const YoloxDetector& detector, const cv::Mat& color_bgr, const cv::Rect& crop) {
  std::vector<Detection> out;
  const cv::Rect frame({0, 0}, color_bgr.size());
  for (Detection d : detector.detect(color_bgr(crop & frame))) {
    const cv::Rect& b = d.box_px;
    const bool cut = (b.x <= 0 && crop.x > 0) || (b.y <= 0 && crop.y > 0) ||
                     (b.br().x >= crop.width && crop.br().x < frame.width) ||
                     (b.br().y >= crop.height && crop.br().y < frame.height);
    if (cut) continue;
    d.box_px += crop.tl();
    out.push_back(d);
  }
  return out;
}

std::vector<Detection> merge_passes(std::vector<Detection> detections, float min_iou) {
  std::stable_sort(detections.begin(), detections.end(),
                   [](const Detection& a, const Detection& b) { return a.score > b.score; });
  std::vector<Detection> kept;
  for (const Detection& d : detections) {
    const bool seen = std::any_of(kept.begin(), kept.end(), [&](const Detection& k) {
      return k.class_id == d.class_id &&
             (iou(k.box_px, d.box_px) > min_iou || overlap_of_smaller(k.box_px, d.box_px) > 0.8);
    });
    if (!seen) kept.push_back(d);
  }
  return kept;
}

std::vector<Detection> detect_in_passes(const YoloxDetector& detector, const cv::Mat& color_bgr,
                                        const std::optional<cv::Rect>& tracked, const DetectionPassesConfig& config) {
  std::vector<Detection> all = detector.detect(color_bgr);
  std::vector<cv::Rect> crops;
  if (tracked && config.zoom) {
    crops.push_back(zoom_crop(*tracked, color_bgr.size(), config));
  } else if (!tracked && config.tiles) {
    crops = tile_grid(color_bgr.size(), config.tile_px, config.tile_overlap);
  }
  if (crops.empty()) return all;
  for (const cv::Rect& crop : crops) {
    for (const Detection& d : detect_in(detector, color_bgr, crop)) all.push_back(d);
  }
  return merge_passes(std::move(all), detector.config().nms_iou);
}

const ConfigTable<DetectionPassesConfig>& detection_passes_fields() {
  using C = DetectionPassesConfig;
  static const ConfigTable<C> table = [] {
    ConfigTable<C> t;
    t.value("tiles", "", "tiles over the whole frame when no target is tracked", &C::tiles)
        .value("tile_px", "px", "a tile's side in frame pixels, scaled up to the network's input", &C::tile_px,
               Bound::at_least_one)
        .value("tile_overlap", "", "of a tile's side, shared with its neighbour", &C::tile_overlap, Bound::fraction)
        .value("zoom", "", "a crop around the tracked target at the camera's full resolution", &C::zoom)
        .value("zoom_context", "", "the zoom crop's side in multiples of the target's larger side", &C::zoom_context,
               Bound::positive)
        .value("min_zoom_crop_px", "px", "the zoom crop's side at least", &C::min_zoom_crop_px, Bound::at_least_one);
    return t;
  }();
  return table;
}

}  // namespace swoop
