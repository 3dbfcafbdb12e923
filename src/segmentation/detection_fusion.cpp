#include "segmentation/detection_fusion.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "segmentation/object_measures.h"

namespace swoop {

namespace {

// The cluster holding the detection: most of the cluster's pixels in its box, at least min_share of the box.
int holding_cluster(const Detection& d, const std::vector<Instance>& clusters, double min_share) {
  int best = -1, best_pixels = 0;
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    const cv::Rect box = d.box_px & cv::Rect(0, 0, clusters[c].mask.cols, clusters[c].mask.rows);
    const int pixels = cv::countNonZero(clusters[c].mask(box));
    if (pixels > best_pixels) best = static_cast<int>(c), best_pixels = pixels;
  }
  return best_pixels >= min_share * d.box_px.area() ? best : -1;
}

// A cluster's pixels, each given to the detection whose box holds it, nearest box centre (in box sizes) first:
// touching objects come apart along their boxes.
std::vector<cv::Mat> split_by_boxes(const cv::Mat& cluster, const std::vector<const Detection*>& detections) {
  std::vector<cv::Mat> parts(detections.size());
  for (cv::Mat& p : parts) p = cv::Mat::zeros(cluster.size(), CV_8UC1);
  const cv::Rect extent = cv::boundingRect(cluster);
  for (int v = extent.y; v < extent.br().y; ++v) {
    for (int u = extent.x; u < extent.br().x; ++u) {
      if (!cluster.at<std::uint8_t>(v, u)) continue;
      std::size_t nearest = 0;
      double nearest_distance = 1e300;
      for (std::size_t i = 0; i < detections.size(); ++i) {
        const cv::Rect& b = detections[i]->box_px;
        const double dx = (u - (b.x + b.width / 2.0)) / b.width, dy = (v - (b.y + b.height / 2.0)) / b.height;
        const double distance = std::max(std::abs(dx), std::abs(dy));  // <= 0.5 inside the box
        if (distance < nearest_distance) nearest = i, nearest_distance = distance;
      }
      parts[nearest].at<std::uint8_t>(v, u) = 255;
    }
  }
  return parts;
}

// Detections of one object under two classes (a "bottle" and a "cup" on one cylinder: NMS is per class) have
// boxes that mostly overlap; each detection's leader is the first (highest score) whose box it overlaps so.
std::vector<std::size_t> same_object_leaders(const std::vector<const Detection*>& ds, double min_iou) {
  std::vector<std::size_t> leader(ds.size());
  for (std::size_t i = 0; i < ds.size(); ++i) {
    leader[i] = i;
    for (std::size_t j = 0; j < i; ++j) {
      const cv::Rect &a = ds[i]->box_px, &b = ds[j]->box_px;
      const double iou = static_cast<double>((a & b).area()) / (a.area() + b.area() - (a & b).area());
      if (leader[j] == j && iou > min_iou) {
        leader[i] = j;
        break;
      }
    }
  }
  return leader;
}

Instance labelled(const Detection& d, cv::Mat mask, const cv::Mat& depth_m, int min_pixels) {
  Instance inst = instance_of(d, mask.size());
  inst.box_px = cv::boundingRect(mask);
  inst.median_depth_m = mask_median_depth_m(mask, depth_m);
  const int pixels = cv::countNonZero(mask & (depth_m > 0.0f));
  inst.mask = std::move(mask);
  if (pixels < min_pixels) {
    inst.mask_problem =
        "its share of the cluster it holds with other detections is " + std::to_string(pixels) + " pixels";
  }
  return inst;
}

// About the box's size: the cluster is the detected object, not it and what it touches. The box may be off
// by much of its width (a box of an earlier frame, the drone moving), so its size is what is compared.
bool sized_like(const Instance& cluster, const Detection& d, double max_area_ratio) {
  return cluster.box_px.area() <= max_area_ratio * d.box_px.area();
}

}  // namespace

std::vector<Instance> fuse_detections(const std::vector<Detection>& detections_in,
                                      const std::vector<Instance>& clusters, const FrameGeometry& frame,
                                      const GeometricSegmenter& geometry, DetectionSource source,
                                      const FusionConfig& config) {
  // Highest score first, so that each cluster's detections are in that order and leaders come first.
  std::vector<Detection> detections = detections_in;
  std::stable_sort(detections.begin(), detections.end(),
                   [](const Detection& a, const Detection& b) { return a.score > b.score; });
  std::vector<std::vector<const Detection*>> held(clusters.size());
  std::vector<Instance> out;
  for (const Detection& d : detections) {
    const int c = holding_cluster(d, clusters, config.min_box_share);
    if (c >= 0) {
      held[static_cast<std::size_t>(c)].push_back(&d);
    } else {
      out.push_back(mask_from_depth(d, frame, geometry, config.depth_mask));  // no cluster: its own depth mask
    }
  }
  std::vector<Instance> unexplained;
  const int min_pixels = config.depth_mask.min_mask_pixels;
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    const std::vector<const Detection*>& ds = held[c];
    if (ds.empty()) {
      unexplained.push_back(clusters[c]);
    } else if (ds.size() > 1) {
      const std::vector<std::size_t> leader = same_object_leaders(ds, config.same_object_box_iou);
      std::vector<const Detection*> objects;
      for (std::size_t i = 0; i < ds.size(); ++i) {
        if (leader[i] == i) objects.push_back(ds[i]);
      }
      const std::vector<cv::Mat> parts = split_by_boxes(clusters[c].mask, objects);
      for (std::size_t i = 0; i < ds.size(); ++i) {
        const auto part = std::find(objects.begin(), objects.end(), ds[leader[i]]) - objects.begin();
        out.push_back(labelled(*ds[i], parts[static_cast<std::size_t>(part)].clone(), frame.depth_m, min_pixels));
      }
    } else if (source == DetectionSource::this_frame ||
               !sized_like(clusters[c], *ds[0], config.max_cluster_to_box_area)) {
      out.push_back(mask_from_depth(*ds[0], frame, geometry, config.depth_mask));  // exact box, or cut at it
    } else {
      out.push_back(labelled(*ds[0], clusters[c].mask.clone(), frame.depth_m, min_pixels));
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const Instance& a, const Instance& b) { return a.score > b.score; });
  measure_objects(out, frame, geometry.rays());
  for (Instance& i : out) {
    i.detection_on_this_frame = source == DetectionSource::this_frame;
    if (!frame.planes.empty()) i.support_up_camera = frame.planes.front().normal;
  }
  out.insert(out.end(), std::make_move_iterator(unexplained.begin()), std::make_move_iterator(unexplained.end()));
  return out;
}

const ConfigTable<FusionConfig>& fusion_fields() {
  static const ConfigTable<FusionConfig> table = [] {
    ConfigTable<FusionConfig> t;
    t.value("min_box_share", "", "a cluster holds a detection when this share of the box's pixels are the cluster's",
            &FusionConfig::min_box_share, Bound::fraction)
        .value("max_cluster_to_box_area", "",
               "a cluster larger than this many times an earlier detection's box is cut at the box",
               &FusionConfig::max_cluster_to_box_area, Bound::positive)
        .value("same_object_box_iou", "", "two detections in one cluster overlapping more are one object",
               &FusionConfig::same_object_box_iou, Bound::fraction)
        .section("depth_mask", depth_mask_fields(), "masks from depth inside a detection's box",
                 &FusionConfig::depth_mask);
    return t;
  }();
  return table;
}

}  // namespace swoop
